// Exit codes of the uavtb command (README): 2 for bad input, 3 for an
// internal error; the message goes to stderr.
#pragma once

#include <iostream>

#include "uavtb/core/status.h"

namespace uavtb::app {

inline int ExitFor(const Status& st) {
  std::cerr << "uavtb: " << st.message() << "\n";
  return st.internal() ? 3 : 2;
}

}  // namespace uavtb::app
