#include <algorithm>
#include <cmath>

#include "uavtb/core/frames.h"
#include "uavtb/sim/autopilot.h"

namespace uavtb::sim {

std::vector<Waypoint> FilletCorners(const Vec3& start, const std::vector<Waypoint>& path,
                                    double radius_m, double max_step_deg) {
  if (radius_m <= 0 || path.size() < 2) return path;
  std::vector<Waypoint> out;
  // The previous point of the polyline as flown so far (a corner's second
  // tangent point moves it forward).
  Vec3 prev = start;
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec3 a = prev, b = path[k].p_world, c = path[k + 1].p_world;
    const Vec2 ab = (b - a).head<2>(), bc = (c - b).head<2>();
    const double lab = ab.norm(), lbc = bc.norm();
    if (lab < 1e-6 || lbc < 1e-6) {
      out.push_back(path[k]);
      prev = b;
      continue;
    }
    const Vec2 u1 = ab / lab, u2 = bc / lbc;
    const double cross = u1.x() * u2.y() - u1.y() * u2.x();
    const double turn = std::atan2(cross, u1.dot(u2));  // signed heading change, left > 0
    if (std::abs(turn) < DegToRad(1.0) || std::abs(turn) > DegToRad(179.0)) {
      out.push_back(path[k]);
      prev = b;
      continue;
    }
    // Tangent distance d = R tan(|turn|/2); the arc must fit on both legs
    // (half of the outgoing leg, which may hold the next corner's arc).
    const double half = std::abs(turn) / 2;
    const double d = std::min({radius_m * std::tan(half), lab, 0.5 * lbc});
    const double r = d / std::tan(half);
    const Vec2 t1 = b.head<2>() - u1 * d;
    const Vec2 left1(-u1.y(), u1.x());
    const Vec2 centre = t1 + (turn > 0 ? 1.0 : -1.0) * r * left1;
    const Vec2 from = t1 - centre;
    const int steps =
        std::max(2, static_cast<int>(std::ceil(RadToDeg(std::abs(turn)) / max_step_deg)));
    const double z1 = a.z() + (b.z() - a.z()) * (1.0 - d / lab),
                 z2 = b.z() + (c.z() - b.z()) * (d / lbc);
    for (int i = 0; i <= steps; ++i) {
      const double f = static_cast<double>(i) / steps;
      const double ang = turn * f;
      const Vec2 p = centre + Eigen::Rotation2Dd(ang) * from;
      out.push_back({Vec3(p.x(), p.y(), z1 + (z2 - z1) * f), path[k].speed_mps});
    }
    prev = out.back().p_world;
  }
  out.push_back(path.back());
  return out;
}

std::vector<Waypoint> EntryTurn(const Vec3& p_world, const Vec3& v_world, const Waypoint& target,
                                double radius_m, double max_step_deg) {
  std::vector<Waypoint> out;
  const Vec2 v = v_world.head<2>();
  if (radius_m <= 0 || v.norm() < 1.0) return out;
  const double heading0 = std::atan2(v.y(), v.x());
  const Vec2 p = p_world.head<2>(), goal = target.p_world.head<2>();
  const Vec2 to_goal = goal - p;
  const double bearing = std::atan2(to_goal.y(), to_goal.x());
  const double turn_dir = WrapAngle(bearing - heading0) >= 0 ? 1.0 : -1.0;
  const double step = DegToRad(max_step_deg);
  if (std::abs(WrapAngle(bearing - heading0)) <= step) return out;
  const Vec2 left(-std::sin(heading0), std::cos(heading0));
  const Vec2 centre = p + turn_dir * radius_m * left;
  if ((goal - centre).norm() <= radius_m) return out;  // the target is inside the turn circle
  // Walk along the circle until the course from the arc point aims at the
  // target (within one step), i.e. the tangent point of the straight leg.
  for (double phi = step; phi < 2 * kPi; phi += step) {
    const Vec2 q = centre + Eigen::Rotation2Dd(turn_dir * phi) * (p - centre);
    const double heading = heading0 + turn_dir * phi;
    const Vec2 d = goal - q;
    out.push_back({Vec3(q.x(), q.y(), p_world.z()), target.speed_mps});
    if (std::abs(WrapAngle(std::atan2(d.y(), d.x()) - heading)) <= step) break;
  }
  return out;
}

}  // namespace uavtb::sim
