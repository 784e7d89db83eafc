#include "run/vehicle_stages.h"

#include <algorithm>

#include "build/builder.h"

namespace uavtb::scenarios {

NavigationStage::NavigationStage(sim::World& world, int vehicle, const std::string& name,
                                 std::unique_ptr<sim::Navigation> navigation)
    : Stage("navigation " + name, "navigation", world.timestep()),
      world_(world),
      vehicle_(vehicle),
      vehicle_name_(name),
      navigation_(std::move(navigation)) {}

void NavigationStage::Connect(Wiring& wiring) {
  nav_ = wiring.Writes<VehicleState>(vehicle_name_ + "/nav");
}

Status NavigationStage::Step(Tick now, StageTimer&) {
  nav_->Publish(now, navigation_->Update(now, world_.TrueState(vehicle_)));
  return Status::Ok();
}

EventsStage::EventsStage(const Scenario& scenario, sim::World& world)
    : Stage("events", "", world.timestep()), s_(scenario), world_(world) {}

void EventsStage::Connect(Wiring& wiring) {
  for (const auto& e : s_.events) {
    if (e.type != EventConfig::Type::kPathChange) continue;
    const bool known = std::any_of(paths_.begin(), paths_.end(),
                                   [&](const auto& p) { return p.first == e.vehicle; });
    if (!known) paths_.emplace_back(e.vehicle, wiring.Writes<PathCommand>(e.vehicle + "/path"));
  }
}

Status EventsStage::Step(Tick now, StageTimer&) {
  const Tick step = world_.timestep();
  auto fires = [&](double t_s) {
    const Tick t = FromSeconds(t_s);
    return t <= now && t > now - step;
  };
  for (const auto& e : s_.events) {
    switch (e.type) {
      case EventConfig::Type::kPathChange:
        if (fires(e.at_s)) {
          for (auto& [vehicle, channel] : paths_) {
            if (vehicle == e.vehicle) channel->Publish(now, PathCommand{now, e.path});
          }
        }
        break;
      case EventConfig::Type::kLeaderLoss: {
        // Level, not edge: hidden while any leader_loss of this vehicle
        // covers `now`, so overlapping events do not un-hide it early.
        bool hidden = false;
        for (const auto& other : s_.events) {
          hidden |= other.type == EventConfig::Type::kLeaderLoss && other.vehicle == e.vehicle &&
                    now >= FromSeconds(other.from_s) && now < FromSeconds(other.to_s);
        }
        world_.SetVisible(LabelIdOf(world_, e.vehicle), !hidden);
        break;
      }
      case EventConfig::Type::kCameraBlackout:
      case EventConfig::Type::kRadioLoss:
        break;  // applied per frame or message: CameraBlackedOut, RadioLost
    }
  }
  return Status::Ok();
}

AutopilotStage::AutopilotStage(sim::World& world, int vehicle, const std::string& name,
                               std::unique_ptr<sim::Autopilot> autopilot)
    : Stage("autopilot " + name, "autopilot", world.timestep(), Phase::kAdvance),
      world_(world),
      vehicle_(vehicle),
      vehicle_name_(name),
      autopilot_(std::move(autopilot)) {}

void AutopilotStage::Connect(Wiring& wiring) {
  nav_ = wiring.Reads<VehicleState>(vehicle_name_ + "/nav");
  setpoint_ = wiring.ReadsOptional<control::VelocityCommand>(vehicle_name_ + "/setpoint");
  path_ = wiring.ReadsOptional<PathCommand>(vehicle_name_ + "/path");
}

Status AutopilotStage::Step(Tick now, StageTimer&) {
  if (path_->published() != paths_seen_) {
    paths_seen_ = path_->published();
    if (const PathCommand* p = path_->Latest(now)) autopilot_->SetPath(p->path);
  }
  if (setpoint_->published() != setpoints_seen_) {
    setpoints_seen_ = setpoint_->published();
    if (const control::VelocityCommand* c = setpoint_->Latest(now)) {
      autopilot_->SetVelocitySetpoint(c->v_world, c->yaw_rad);
    }
  }
  const VehicleState* nav = nav_->Latest(now);
  if (nav == nullptr) return Status::Internal(name() + ": no navigation estimate");
  world_.SetMotorCommands(vehicle_, autopilot_->Update(*nav, ToSeconds(period())));
  return Status::Ok();
}

PhysicsStage::PhysicsStage(sim::World& world)
    : Stage("physics", "physics", world.timestep(), Phase::kAdvance), world_(world) {}

Status PhysicsStage::Step(Tick, StageTimer&) {
  world_.Step();
  return Status::Ok();
}

}  // namespace uavtb::scenarios
