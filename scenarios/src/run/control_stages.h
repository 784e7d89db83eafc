// The stages of a follower: the leader's radio link, the formation
// controller, the camera gimbal, and the observer of its track.
#pragma once

#include <optional>
#include <string>

#include "build/builder.h"
#include "run/messages.h"
#include "uavtb/control/formation_controller.h"
#include "uavtb/control/gimbal.h"
#include "uavtb/control/leader_select.h"
#include "uavtb/control/radio_link.h"
#include "uavtb/scenarios/run/stage.h"

namespace uavtb::scenarios {

// The leader's side of a radio link: at the radio's rate the leader's
// navigation estimate (<leader>/nav) goes out as a message that reaches
// <follower>/radio latency_ms later, unless a scheduled fade or a
// radio_loss event takes it.
class RadioLinkStage final : public Stage {
 public:
  RadioLinkStage(const Scenario& s, const ControllerConfig& c, Tick period, Tick latency,
                 std::uint64_t seed);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  const Scenario& s_;
  const ControllerConfig& c_;
  Tick latency_;
  control::RadioLink link_;
  Channel<VehicleState>* leader_nav_ = nullptr;
  Channel<control::RadioMessage>* out_ = nullptr;
};

// The formation controller (control/formation_controller.h): from its own
// navigation estimate and the leader estimates it follows (the camera's
// <camera>/estimate, the radio's <vehicle>/radio, or both), a velocity
// setpoint (<vehicle>/setpoint); the point where it expects its leader
// (<camera>/prior: the pipeline's search prior and the gimbal's target);
// and what it did (<vehicle>/formation) for the observers.
class FormationStage final : public Stage {
 public:
  FormationStage(const ControllerConfig& c, Tick period);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  const ControllerConfig& c_;
  control::FormationState state_;
  Channel<VehicleState>* nav_ = nullptr;
  Channel<perception::LeaderEstimate>* vision_ = nullptr;  // null: radio only
  Channel<control::RadioMessage>* radio_ = nullptr;        // null: no radio
  Channel<control::VelocityCommand>* setpoint_ = nullptr;
  Channel<perception::TargetPrior>* prior_ = nullptr;  // null: no camera
  Channel<FormationStatus>* status_ = nullptr;
};

// A pan/tilt gimbal (control/gimbal.h) turning `camera` towards the
// controller's <camera>/prior at the controller's rate; it moves the
// camera's mount in the World.
class GimbalStage final : public Stage {
 public:
  GimbalStage(sim::World& world, const CameraConfig& camera, const control::GimbalOptions& options,
              Tick period);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  sim::World& world_;
  const CameraConfig& camera_;
  control::GimbalOptions options_;
  int vehicle_;
  control::GimbalState state_;
  Channel<VehicleState>* nav_ = nullptr;
  Channel<perception::TargetPrior>* prior_ = nullptr;
};

// The track state the controller saw, per control period, until the run's
// last tick (metrics: lost and tracked time).
class FormationObserverStage final : public Stage {
 public:
  FormationObserverStage(const ControllerConfig& c, Tick period, Tick end,
                         MetricsAccumulator& metrics);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  std::string vehicle_;
  Tick end_;
  MetricsAccumulator& metrics_;
  Channel<FormationStatus>* status_ = nullptr;
};

}  // namespace uavtb::scenarios
