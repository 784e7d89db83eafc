#include "runner_link.h"

#include "uavtb/core/frames.h"

namespace uavtb::scenarios {

using perception::LeaderEstimate;
using perception::TrackState;

void SendRadio(const Scenario& s, const RunState& run, Tick t, ControllerStage& ctl) {
  if (!ctl.radio || !run.scheduler->Due(ctl.radio_schedule_id, t)) return;
  if (ctl.radio->InDropout(t) || RadioLost(s, ctl.config->vehicle, t)) return;
  const control::RadioMessage m = ctl.radio->Send(t, run.world->EgoState(ctl.leader_vehicle));
  ctl.radio_messages.Push(t + ctl.radio_latency, m);
}

std::optional<LeaderEstimate> VisionEstimate(RunState& run, const ControllerStage& ctl, Tick t) {
  if (ctl.camera_stage < 0 || ctl.config->source == control::LeaderSource::kRadio) {
    return std::nullopt;
  }
  const LeaderEstimate* e = run.cameras[ctl.camera_stage].estimates.Latest(t);
  return e ? std::optional<LeaderEstimate>(*e) : std::nullopt;
}

std::optional<LeaderEstimate> RadioEstimate(ControllerStage& ctl, Tick t) {
  if (!ctl.radio) return std::nullopt;
  const control::RadioMessage* m = ctl.radio_messages.Latest(t);
  if (m == nullptr) return std::nullopt;
  return control::RadioEstimate(*ctl.config->radio, *m, t);
}

Status SteerCamera(RunState& run, ControllerStage& ctl, const control::FormationInput& in,
                   double dt) {
  if (ctl.camera_stage < 0) return Status::Ok();
  CameraStage& cam = run.cameras[ctl.camera_stage];
  const Vec3 expected = control::GimbalTarget(
      ctl.config->formation.offset_leader_frame, in.ego, ctl.has_estimate ? &in.leader : nullptr,
      in.now, YawOf(in.ego.q_world_body), ctl.config->formation.max_extrapolation_s);
  if (cam.pipeline) cam.pipeline->SetExpectedLeader(expected);
  if (!ctl.config->gimbal) return Status::Ok();
  const sim::CameraMount& base = cam.config->mount;
  const control::GimbalInput gimbal{in.ego, base.pos_body, base.rpy_deg, expected};
  ctl.gimbal = control::StepGimbal(*ctl.config->gimbal, gimbal, ctl.gimbal, dt);
  return run.world->SetCameraMount(cam.vehicle, cam.config->name,
                                   control::GimbalMountRpy(base.rpy_deg, ctl.gimbal));
}

}  // namespace uavtb::scenarios
