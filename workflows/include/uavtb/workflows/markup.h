// Text for XML and HTML reports (regress's JUnit XML and HTML page, sweep's
// HTML page): & < > " ' escaped, the control characters XML 1.0 forbids
// dropped (newline and tab kept). Safe in element text and in quoted
// attributes of both.
#pragma once

#include <string>
#include <string_view>

namespace uavtb::workflows {

std::string EscapeMarkup(std::string_view text);

}  // namespace uavtb::workflows
