// The runner's leader links: the leader's radio messages, the choice of
// the estimate a formation controller follows, and the camera's prior and
// gimbal (docs/scenarios.md, Leader links). Private to the runner.
#pragma once

#include <optional>

#include "build/builder.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// The leader sends its navigation state when controller `ctl`'s radio is
// due at `t`, unless a scheduled fade or a radio_loss event takes it.
void SendRadio(const Scenario& s, const RunState& run, Tick t, ControllerStage& ctl);

// The newest camera estimate the controller may see at `t` (none when it
// follows the radio alone or nothing has arrived).
std::optional<perception::LeaderEstimate> VisionEstimate(RunState& run, const ControllerStage& ctl,
                                                         Tick t);
// The newest radio message that has arrived by `t`, as an estimate.
std::optional<perception::LeaderEstimate> RadioEstimate(ControllerStage& ctl, Tick t);

// The held leader estimate, or without one the point where the topology
// puts the leader from the follower's own yaw (control::GimbalTarget),
// becomes the camera pipeline's prior, and the gimbal, if any, turns the
// camera towards it.
Status SteerCamera(RunState& run, ControllerStage& ctl, const control::FormationInput& in,
                   double dt);

}  // namespace uavtb::scenarios
