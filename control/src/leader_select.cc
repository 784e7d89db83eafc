#include "uavtb/control/leader_select.h"

namespace uavtb::control {

using perception::LeaderEstimate;
using perception::TrackState;

const char* LeaderSourceName(LeaderSource source) {
  switch (source) {
    case LeaderSource::kVision:
      return "vision";
    case LeaderSource::kRadio:
      return "radio";
    case LeaderSource::kBoth:
      return "both";
  }
  return "unknown";
}

LeaderEstimate SelectLeader(LeaderSource source, const std::optional<LeaderEstimate>& vision,
                            const std::optional<LeaderEstimate>& radio) {
  auto in = [](const std::optional<LeaderEstimate>& e, TrackState s) { return e && e->state == s; };
  switch (source) {
    case LeaderSource::kVision:
      return vision.value_or(LeaderEstimate{});
    case LeaderSource::kRadio:
      return radio.value_or(LeaderEstimate{});
    case LeaderSource::kBoth:
      break;
  }
  if (in(vision, TrackState::kTracked)) return *vision;
  if (in(radio, TrackState::kTracked)) return *radio;
  if (in(vision, TrackState::kCoasting)) return *vision;
  if (in(radio, TrackState::kCoasting)) return *radio;
  return vision ? *vision : radio.value_or(LeaderEstimate{});
}

}  // namespace uavtb::control
