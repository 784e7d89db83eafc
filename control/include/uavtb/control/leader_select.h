// Which leader estimate a formation controller follows: the camera's, the
// leader's radio messages (radio_link.h), or the freshest of both.
#pragma once

#include <optional>

#include "uavtb/perception/messages.h"

namespace uavtb::control {

enum class LeaderSource { kVision, kRadio, kBoth };
const char* LeaderSourceName(LeaderSource source);

// kVision / kRadio: that estimate (lost when there is none). kBoth: the
// freshest kind of information first: a tracked camera estimate, else a
// tracked (fresh) radio one, else the camera's coasting prediction, else the
// radio's coasting one, else lost.
perception::LeaderEstimate SelectLeader(LeaderSource source,
                                        const std::optional<perception::LeaderEstimate>& vision,
                                        const std::optional<perception::LeaderEstimate>& radio);

}  // namespace uavtb::control
