// The stages that sense and move the vehicles: each vehicle's navigation
// (its estimate of its own state, sim/navigation.h) and autopilot, the
// scenario's scripted events, and the physics step.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "run/messages.h"
#include "uavtb/scenarios/run/stage.h"
#include "uavtb/scenarios/scenario.h"
#include "uavtb/sim/autopilot.h"
#include "uavtb/sim/navigation.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {

// Writes <vehicle>/nav every physics step: the navigation model's estimate
// from the vehicle's true state.
class NavigationStage final : public Stage {
 public:
  NavigationStage(sim::World& world, int vehicle, const std::string& name,
                  std::unique_ptr<sim::Navigation> navigation);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  sim::World& world_;
  int vehicle_;
  std::string vehicle_name_;
  std::unique_ptr<sim::Navigation> navigation_;
  Channel<VehicleState>* nav_ = nullptr;
};

// The scenario's time-triggered events: path changes (written to
// <vehicle>/path), leader losses (the vehicle hidden from every camera).
// Camera blackouts and radio losses are applied by the camera rigs and
// radio links themselves. An event at time t fires on the first tick at or
// after t.
class EventsStage final : public Stage {
 public:
  EventsStage(const Scenario& scenario, sim::World& world);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  const Scenario& s_;
  sim::World& world_;
  std::vector<std::pair<std::string, Channel<PathCommand>*>> paths_;  // per vehicle with events
};

// The vehicle's autopilot, every physics step: the newest setpoint
// (<vehicle>/setpoint) or path (<vehicle>/path) that arrived, then one
// update from the navigation estimate, whose rotor commands go to the World.
class AutopilotStage final : public Stage {
 public:
  AutopilotStage(sim::World& world, int vehicle, const std::string& name,
                 std::unique_ptr<sim::Autopilot> autopilot);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  sim::World& world_;
  int vehicle_;
  std::string vehicle_name_;
  std::unique_ptr<sim::Autopilot> autopilot_;
  Channel<VehicleState>* nav_ = nullptr;
  Channel<control::VelocityCommand>* setpoint_ = nullptr;
  Channel<PathCommand>* path_ = nullptr;
  std::uint64_t setpoints_seen_ = 0, paths_seen_ = 0;
};

class PhysicsStage final : public Stage {
 public:
  explicit PhysicsStage(sim::World& world);
  void Connect(Wiring&) override {}
  Status Step(Tick now, StageTimer& timer) override;

 private:
  sim::World& world_;
};

}  // namespace uavtb::scenarios
