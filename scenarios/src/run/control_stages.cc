#include "run/control_stages.h"

#include "uavtb/core/frames.h"

namespace uavtb::scenarios {

using perception::LeaderEstimate;

RadioLinkStage::RadioLinkStage(const Scenario& s, const ControllerConfig& c, Tick period,
                               Tick latency, std::uint64_t seed)
    : Stage("radio " + c.leader + "/" + c.vehicle, "", period),
      s_(s),
      c_(c),
      latency_(latency),
      // Each link draws from Rng(seed, "radio", "<leader>/<follower>").
      link_(*c.radio, seed, c.leader + "/" + c.vehicle) {}

void RadioLinkStage::Connect(Wiring& wiring) {
  leader_nav_ = wiring.Reads<VehicleState>(c_.leader + "/nav");
  out_ = wiring.Writes<control::RadioMessage>(c_.vehicle + "/radio");
}

Status RadioLinkStage::Step(Tick now, StageTimer&) {
  if (link_.InDropout(now) || RadioLost(s_, c_.vehicle, now)) return Status::Ok();
  const VehicleState* nav = leader_nav_->Latest(now);
  if (nav == nullptr) return Status::Internal(name() + ": no navigation estimate of the leader");
  out_->Publish(now, now + latency_, link_.Send(now, *nav));
  return Status::Ok();
}

FormationStage::FormationStage(const ControllerConfig& c, Tick period)
    : Stage("formation " + c.vehicle, "control", period), c_(c) {}

void FormationStage::Connect(Wiring& wiring) {
  nav_ = wiring.Reads<VehicleState>(c_.vehicle + "/nav");
  if (!c_.camera.empty()) {
    const std::string cam = c_.vehicle + "/" + c_.camera;
    if (c_.source != control::LeaderSource::kRadio) {
      vision_ = wiring.Reads<LeaderEstimate>(cam + "/estimate");
    }
    prior_ = wiring.Writes<perception::TargetPrior>(cam + "/prior");
  }
  if (c_.radio) radio_ = wiring.Reads<control::RadioMessage>(c_.vehicle + "/radio");
  setpoint_ = wiring.Writes<control::VelocityCommand>(c_.vehicle + "/setpoint");
  status_ = wiring.Writes<FormationStatus>(c_.vehicle + "/formation");
}

Status FormationStage::Step(Tick now, StageTimer&) {
  const VehicleState* nav = nav_->Latest(now);
  if (nav == nullptr) return Status::Internal(name() + ": no navigation estimate");
  control::FormationInput in;
  in.now = now;
  in.ego = *nav;
  // A gimballed camera stays on the leader whatever the nose does.
  if (c_.gimbal) in.yaw = control::YawMode::kLeaderHeading;
  std::optional<LeaderEstimate> vision, radio;
  if (vision_) {
    if (const LeaderEstimate* e = vision_->Latest(now)) vision = *e;
  }
  if (radio_) {
    if (const control::RadioMessage* m = radio_->Latest(now)) {
      radio = control::RadioEstimate(*c_.radio, *m, now);
    }
  }
  in.leader = control::SelectLeader(c_.source, vision, radio);
  const bool has_estimate = c_.source == control::LeaderSource::kVision  ? vision.has_value()
                            : c_.source == control::LeaderSource::kRadio ? radio.has_value()
                                                                         : vision || radio;
  const double dt = ToSeconds(period());
  const control::VelocityCommand command = control::ComputeFormation(c_.formation, in, state_, dt);
  setpoint_->Publish(now, command);
  if (prior_) {
    // The held leader estimate, or without one the point where the topology
    // puts the leader from the follower's own yaw.
    const Vec3 expected = control::GimbalTarget(
        c_.formation.offset_leader_frame, in.ego, has_estimate ? &in.leader : nullptr, in.now,
        YawOf(in.ego.q_world_body), c_.formation.max_extrapolation_s);
    prior_->Publish(now, perception::TargetPrior{now, expected});
  }
  status_->Publish(now, FormationStatus{now, in.leader, has_estimate, command, dt});
  return Status::Ok();
}

GimbalStage::GimbalStage(sim::World& world, const CameraConfig& camera,
                         const control::GimbalOptions& options, Tick period)
    : Stage("gimbal " + camera.vehicle + "/" + camera.name, "control", period),
      world_(world),
      camera_(camera),
      options_(options),
      vehicle_(world.VehicleIndex(camera.vehicle)) {}

void GimbalStage::Connect(Wiring& wiring) {
  nav_ = wiring.Reads<VehicleState>(camera_.vehicle + "/nav");
  prior_ = wiring.Reads<perception::TargetPrior>(camera_.vehicle + "/" + camera_.name + "/prior");
}

Status GimbalStage::Step(Tick now, StageTimer&) {
  const VehicleState* nav = nav_->Latest(now);
  const perception::TargetPrior* target = prior_->Latest(now);
  if (nav == nullptr || target == nullptr) return Status::Ok();
  const sim::CameraMount& base = camera_.mount;
  const control::GimbalInput in{*nav, base.pos_body, base.rpy_deg, target->p_world};
  state_ = control::StepGimbal(options_, in, state_, ToSeconds(period()));
  const Status st =
      world_.SetCameraMount(vehicle_, camera_.name, control::GimbalMountRpy(base.rpy_deg, state_));
  return st.ok() || st.internal() ? st : Status::Internal(st.message());
}

FormationObserverStage::FormationObserverStage(const ControllerConfig& c, Tick period, Tick end,
                                               MetricsAccumulator& metrics)
    : Stage("track " + c.vehicle, "", period), vehicle_(c.vehicle), end_(end), metrics_(metrics) {}

void FormationObserverStage::Connect(Wiring& wiring) {
  status_ = wiring.Reads<FormationStatus>(vehicle_ + "/formation");
}

Status FormationObserverStage::Step(Tick now, StageTimer&) {
  const FormationStatus* s = status_->Latest(now);
  // The period after the last tick is not simulated, so it is not counted.
  if (s != nullptr && s->stamp == now && now < end_) {
    metrics_.AddTrackState(s->leader.state, s->dt_s);
  }
  return Status::Ok();
}

}  // namespace uavtb::scenarios
