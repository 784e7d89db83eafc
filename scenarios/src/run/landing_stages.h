// The stages of a landing vehicle (docs/landing.md): the landing-spot
// pipeline on its camera, the landing controller, and the observer that
// judges the touchdown from ground truth.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "build/builder.h"
#include "run/messages.h"
#include "uavtb/perception/landing/landing_spot.h"
#include "uavtb/scenarios/run/stage.h"

namespace uavtb::scenarios {

// The landing-spot pipeline on one camera: reads <camera>/frame, the
// vehicle's <vehicle>/nav and the controller's committed spot
// (<camera>/prior); writes <camera>/landing_spot after the camera's
// latency.
class LandingPipelineStage final : public Stage {
 public:
  LandingPipelineStage(CameraStats& stats, const perception::LandingSpotOptions& options);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  CameraStats& stats_;
  perception::LandingSpotFinder finder_;
  Channel<render::Frame>* frame_ = nullptr;
  Channel<VehicleState>* nav_ = nullptr;
  Channel<perception::TargetPrior>* prior_ = nullptr;
  Channel<perception::LandingSpotEstimate>* spot_ = nullptr;
  Tick last_available_ = 0;
};

// The landing controller (control/landing_controller.h): from the vehicle's
// navigation estimate and <camera>/landing_spot, a velocity setpoint
// (<vehicle>/setpoint), the committed spot for the pipeline
// (<camera>/prior) and what it did (<vehicle>/landing).
class LandingControlStage final : public Stage {
 public:
  LandingControlStage(const ControllerConfig& c, Tick period);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  const ControllerConfig& c_;
  control::LandingState state_;
  int aborts_ = 0;
  Channel<VehicleState>* nav_ = nullptr;
  Channel<perception::LandingSpotEstimate>* spot_ = nullptr;
  Channel<control::VelocityCommand>* setpoint_ = nullptr;
  Channel<perception::TargetPrior>* prior_ = nullptr;
  Channel<LandingStatus>* status_ = nullptr;
};

// Judges a landing from ground truth, per control period: when the
// controller first commits (time to decision), each abort, and the
// touchdown (the vehicle's true height within kGroundContactM of the
// ground, no longer sinking): the time, and the true clearance, the
// horizontal distance from the vehicle to the nearest actor's footprint
// (people, cars, structures; not "ground" patches). Static structure in the
// world file does not count. Also: the closest the vehicle came to a
// person below kPersonWatchM, and, while it hovers evaluating, the parallax
// in pixels that a kParallaxStructureM tall structure shows over 1/alpha
// frames of the camera (the wander that makes structure visible,
// docs/landing.md).
class LandingObserverStage final : public Stage {
 public:
  // The quadrotor's body origin rests 0.17 m above the ground.
  static constexpr double kGroundContactM = 0.3;
  static constexpr double kPersonWatchM = 10.0;
  static constexpr double kParallaxStructureM = 3.0;
  LandingObserverStage(const Scenario& s, const sim::World& world, const ControllerConfig& c,
                       Tick period, LandingMetrics& metrics);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  // Horizontal distance to the nearest footprint of an actor of a category
  // that `counts`.
  template <typename Counts>
  double NearestFootprint(const Vec2& p, Counts counts) const;
  void WatchParallax(const LandingStatus& st, const VehicleState& truth, double height);

  const sim::World& world_;
  const ControllerConfig& c_;
  int vehicle_;
  LandingMetrics& metrics_;
  Channel<LandingStatus>* status_ = nullptr;
  double focal_px_ = 0.0;          // of the controller's camera
  int parallax_frames_ = 10;       // 1/alpha frames, in control periods
  std::vector<Vec2> hover_track_;  // true horizontal positions while evaluating
};

}  // namespace uavtb::scenarios
