#include "support/flight_scenario.h"

#include <cmath>

#include "uavtb/core/frames.h"

namespace uavtb::perception::testing {

Flight::Flight(const FlightOptions& options) : opt_(options) {}

double Flight::turn_end_s() const {
  return opt_.turn_start_s + opt_.turn_deg / opt_.turn_rate_deg_s;
}

double Flight::HeadingAt(double t_s) const {
  if (t_s <= opt_.turn_start_s) return 0.0;
  if (t_s >= turn_end_s()) return DegToRad(opt_.turn_deg);
  return DegToRad(opt_.turn_rate_deg_s) * (t_s - opt_.turn_start_s);
}

LeaderTruth Flight::Leader(double t_s) const {
  // Straight along x, a circular arc of radius V / omega, then straight.
  const double v = opt_.speed_mps, omega = DegToRad(opt_.turn_rate_deg_s);
  const double t1 = opt_.turn_start_s, t2 = turn_end_s();
  Vec3 p(0, 0, 30);
  p.x() += v * std::min(t_s, t1);
  if (t_s > t1) {
    const double psi = HeadingAt(t_s);
    p.x() += v / omega * std::sin(psi);
    p.y() += v / omega * (1 - std::cos(psi));
  }
  const double psi = HeadingAt(t_s);
  if (t_s > t2) p += v * (t_s - t2) * Vec3(std::cos(psi), std::sin(psi), 0);
  return {p, v * Vec3(std::cos(psi), std::sin(psi), 0), psi};
}

VehicleState Flight::Follower(double t_s) const {
  const double lagged = HeadingAt(t_s - opt_.follower_lag_s);
  const LeaderTruth leader = Leader(t_s);
  VehicleState ego;
  ego.stamp = FromSeconds(t_s);
  ego.p_world = leader.p_world + RotZ(lagged) * Vec3(-opt_.trail_m, 0, 0) +
                Vec3(0, 1.5 * std::sin(0.4 * t_s), 0.8 * std::sin(0.3 * t_s));
  ego.v_world = leader.v_world;  // only used as ego information, not by the tracker
  const Vec3 to_leader = leader.p_world - ego.p_world;
  const double yaw = std::atan2(to_leader.y(), to_leader.x()) + DegToRad(2.0 * std::sin(1.3 * t_s));
  const double pitch = DegToRad(6.0 + 3.0 * std::sin(0.7 * t_s));  // nose down in forward flight
  const double roll = DegToRad(2.0 * std::sin(0.9 * t_s));
  ego.q_world_body = QuatFromRpy(roll, pitch, yaw);
  return ego;
}

render::CameraModel FollowerCamera() {
  render::CameraModel cam = render::CameraModel::FromFovy(60.0, 640, 480);
  cam.SetMount(Vec3(0.15, 0, 0), render::MountRotation(Vec3::Zero()));
  return cam;
}

std::optional<Vec4> ProjectedExtent(const LeaderTruth& leader, const render::CameraModel& camera,
                                    const VehicleState& ego) {
  constexpr double kArm = 0.225, kRotor = 0.127;
  constexpr int kRim = 128;
  const Mat3 R_world_leader = QuatFromRpy(0, DegToRad(8.0), leader.yaw_rad).toRotationMatrix();
  const Mat3 R_world_body = ego.q_world_body.toRotationMatrix();
  const Mat3 R_world_cam = R_world_body * camera.R_body_cam();
  const Vec3 p_world_cam = ego.p_world + R_world_body * camera.p_body_cam();
  Vec4 ext(1e9, 1e9, -1e9, -1e9);
  for (int k = 0; k < 4; ++k) {
    const double theta = kPi / 4 + k * kPi / 2;
    const Vec3 axis_body = kArm * Vec3(std::cos(theta), std::sin(theta), 0);
    for (int i = 0; i < kRim; ++i) {
      const double phi = 2 * kPi * i / kRim;
      const Vec3 rim_body = axis_body + kRotor * Vec3(std::cos(phi), std::sin(phi), 0);
      const Vec3 p_cam =
          R_world_cam.transpose() * (leader.p_world + R_world_leader * rim_body - p_world_cam);
      const std::optional<Vec2> uv = camera.Project(p_cam);
      if (!uv) return std::nullopt;
      ext = Vec4(std::min(ext[0], uv->x()), std::min(ext[1], uv->y()), std::max(ext[2], uv->x()),
                 std::max(ext[3], uv->y()));
    }
  }
  return ext;
}

Detection QuantisedDetection(const Vec4& extent, Rng& rng, double dither_px) {
  // Pixel i is in the blob when its centre lies inside [lo, hi]: columns
  // ceil(lo) .. floor(hi).
  auto edges = [&](double lo, double hi) {
    const double first = std::ceil(lo + rng.Uniform(-dither_px, dither_px));
    const double last = std::floor(hi + rng.Uniform(-dither_px, dither_px));
    return std::pair{first, std::max(last - first + 1, 1.0)};
  };
  const auto [x, w] = edges(extent[0], extent[2]);
  const auto [y, h] = edges(extent[1], extent[3]);
  Detection d;
  d.box = cv::Rect2d(x - 0.5, y - 0.5, w, h);  // continuous edges of pixels x .. x + w - 1
  d.centroid_px = Vec2(x + 0.5 * (w - 1), y + 0.5 * (h - 1));
  d.area_px = w * h * 0.5;
  d.score = 0.5;
  return d;
}

}  // namespace uavtb::perception::testing
