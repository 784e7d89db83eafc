#include "uavtb/perception/messages.h"

namespace uavtb::perception {

const char* TrackStateName(TrackState s) {
  switch (s) {
    case TrackState::kTracked:
      return "tracked";
    case TrackState::kCoasting:
      return "coasting";
    case TrackState::kLost:
      return "lost";
  }
  return "unknown";
}

}  // namespace uavtb::perception
