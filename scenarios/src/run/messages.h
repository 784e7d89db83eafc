// The run's own messages between stages (the others are the libraries':
// render::Frame, VehicleState as a navigation estimate, perception's
// LeaderEstimate, Detections and TargetPrior, control's RadioMessage and
// VelocityCommand). Channel names (docs/design.md, Stages and messages):
//
//   <vehicle>/nav                  VehicleState       navigation -> everyone on board
//   <vehicle>/<camera>/frame       render::Frame      camera rig -> pipeline, observers
//   <vehicle>/<camera>/truth       FrameTruth         camera rig -> observers only
//   <vehicle>/<camera>/estimate    LeaderEstimate     pipeline -> controller
//   <vehicle>/<camera>/detections  Detections         pipeline -> observers (overlays)
//   <vehicle>/<camera>/prior       TargetPrior        controller -> pipeline, gimbal
//   <vehicle>/radio                RadioMessage       radio link -> controller
//   <vehicle>/setpoint             VelocityCommand    controller -> autopilot
//   <vehicle>/formation            FormationStatus    controller -> observers
//   <vehicle>/path                 PathCommand        events -> autopilot
//   <vehicle>/<camera>/landing_spot  LandingSpotEstimate  landing pipeline -> landing controller
//   <vehicle>/landing              LandingStatus      landing controller -> recorder, observers
#pragma once

#include <vector>

#include "uavtb/control/formation_controller.h"
#include "uavtb/control/landing_controller.h"
#include "uavtb/core/tick.h"
#include "uavtb/perception/messages.h"
#include "uavtb/render/frame.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/sim/autopilot.h"

namespace uavtb::scenarios {

// What the simulator knows about a frame: for labels, metrics and videos,
// never for perception.
struct FrameTruth {
  Tick stamp = 0;
  render::GroundTruth truth;
  std::vector<render::InjectionRecord> injections;  // what the chain applied
  bool blacked_out = false;                         // a camera_blackout event
};

// What a formation controller followed and commanded at one of its ticks.
struct FormationStatus {
  Tick stamp = 0;
  perception::LeaderEstimate leader;  // the estimate it followed
  bool has_estimate = false;          // false: it had none (leader unknown)
  control::VelocityCommand command;
  double dt_s = 0;  // its period
};

// What a landing controller saw and commanded at one of its ticks.
struct LandingStatus {
  Tick stamp = 0;
  perception::LandingSpotEstimate spot;  // the estimate it used
  bool has_estimate = false;
  control::LandingCommand command;
  int aborts = 0;  // relocations so far
  bool forced = false;
};

// A new path for a vehicle's autopilot (a path_change event).
struct PathCommand {
  Tick stamp = 0;
  std::vector<sim::Waypoint> path;
};

}  // namespace uavtb::scenarios
