// Pan/tilt gimbal (see the header).
#include "uavtb/control/gimbal.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "uavtb/core/frames.h"

namespace uavtb::control {
namespace {

// Moves `from` towards `to` by at most `step`, then clamps to +-limit.
double Slew(double from, double to, double step, double limit) {
  const double moved = from + std::clamp(to - from, -step, step);
  return std::clamp(moved, -limit, limit);
}

}  // namespace

Status GimbalOptions::Validate() const {
  for (const auto& [name, value, hi] : {std::tuple{"max_rate_deg_s", max_rate_deg_s, 3600.0},
                                        {"pan_limit_deg", pan_limit_deg, 180.0},
                                        {"tilt_limit_deg", tilt_limit_deg, 90.0}}) {
    if (!(value > 0 && value <= hi)) {
      return Status::Error(std::string("gimbal: ") + name + " must be in (0, " +
                           FormatNumber(hi) + "], got " + FormatNumber(value));
    }
  }
  return Status::Ok();
}

Vec3 ExpectedLeaderPosition(const Vec3& offset_leader_frame, const Vec3& p_follower_world,
                            double leader_heading_rad) {
  return p_follower_world - RotZ(leader_heading_rad) * offset_leader_frame;
}

Vec3 GimbalTarget(const Vec3& offset_leader_frame, const VehicleState& ego,
                  const perception::LeaderEstimate* leader, Tick now, double fallback_heading_rad,
                  double max_extrapolation_s) {
  if (leader == nullptr || leader->state == perception::TrackState::kLost ||
      !leader->p_world.allFinite()) {
    return ExpectedLeaderPosition(offset_leader_frame, ego.p_world, fallback_heading_rad);
  }
  const double age_s = std::clamp(ToSeconds(now - leader->stamp), 0.0, max_extrapolation_s);
  const Vec3 v = leader->v_world.allFinite() ? leader->v_world : Vec3::Zero();
  return leader->p_world + v * age_s;
}

GimbalState StepGimbal(const GimbalOptions& o, const GimbalInput& in, const GimbalState& state,
                       double dt) {
  const Mat3 R_world_body = in.ego.q_world_body.normalized().toRotationMatrix();
  const Vec3 p_cam_world = in.ego.p_world + R_world_body * in.mount_pos_body;
  const Vec3 to_target = in.target_world - p_cam_world;
  if (to_target.norm() < 1e-6 || !to_target.allFinite()) return state;
  GimbalState next = state;
  const double azimuth = RadToDeg(std::atan2(to_target.y(), to_target.x()));
  const double elevation = RadToDeg(std::atan2(to_target.z(), to_target.head<2>().norm()));
  if (!state.pointing) {
    next.pointing = true;
    next.azimuth_deg = azimuth;
    next.elevation_deg = elevation;
  } else {
    const double step = o.max_rate_deg_s * std::max(dt, 0.0);
    const double d_az = RadToDeg(WrapAngle(DegToRad(azimuth - state.azimuth_deg)));
    next.azimuth_deg = RadToDeg(
        WrapAngle(DegToRad(state.azimuth_deg + std::clamp(d_az, -step, step))));
    next.elevation_deg = Slew(state.elevation_deg, elevation, step, 90.0);
  }
  // The joints that hold that pointing: the optical axis of mount angles
  // (r, p, y) is (cos p cos y, cos p sin y, sin p) in the body frame
  // (sim::CameraMount), whatever r.
  const double az = DegToRad(next.azimuth_deg), el = DegToRad(next.elevation_deg);
  const Vec3 d = R_world_body.transpose() *
                 Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const double yaw_deg = RadToDeg(std::atan2(d.y(), d.x()));
  const double pitch_deg = RadToDeg(std::atan2(d.z(), d.head<2>().norm()));
  next.pan_deg = std::clamp(RadToDeg(WrapAngle(DegToRad(yaw_deg - in.mount_rpy_deg.z()))),
                            -o.pan_limit_deg, o.pan_limit_deg);
  next.tilt_deg =
      std::clamp(pitch_deg - in.mount_rpy_deg.y(), -o.tilt_limit_deg, o.tilt_limit_deg);
  return next;
}

Vec3 GimbalMountRpy(const Vec3& mount_rpy_deg, const GimbalState& state) {
  return mount_rpy_deg + Vec3(0.0, state.tilt_deg, state.pan_deg);
}

}  // namespace uavtb::control
