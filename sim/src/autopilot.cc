#include "uavtb/sim/autopilot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "uavtb/core/frames.h"

namespace uavtb::sim {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, the autopilot's nominal model
// Derivative terms act on low-passed measurements so that motor-lag ripple
// does not reach the rotors amplified.
constexpr double kDerivativeCutoffHz = 25.0;
// Lowest vertical specific force we ask for (fraction of g): keeps the thrust
// positive and the tilt limit meaningful while descending hard.
constexpr double kMinLiftFraction = 0.3;
// Below this horizontal speed setpoint the path heading is undefined; hold yaw.
constexpr double kMinSpeedForHeading = 0.5;  // m/s

double LowPassGain(double dt) {
  const double rc = 1.0 / (2.0 * kPi * kDerivativeCutoffHz);
  return dt / (rc + dt);
}

// Horizontal part limited in norm (keeps the direction), vertical per axis.
Vec3 SaturateXyZ(const Vec3& v, double max_xy, double max_z) {
  Vec3 out = v;
  const double xy = v.head<2>().norm();
  if (xy > max_xy) out.head<2>() *= max_xy / xy;
  out.z() = std::clamp(v.z(), -max_z, max_z);
  return out;
}

// A canonical quaternion (w >= 0) represents the shorter of the two rotations.
Quat Canonical(const Quat& q) { return q.w() < 0.0 ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q; }

Status Positive(double value, const char* name) {
  if (value > 0.0) return Status::Ok();
  return Status::Error(std::string("autopilot option ") + name + " must be > 0 (got " +
                       std::to_string(value) + ")");
}

Status NonNegative(double value, const char* name) {
  if (value >= 0.0) return Status::Ok();
  return Status::Error(std::string("autopilot option ") + name + " must be >= 0 (got " +
                       std::to_string(value) + ")");
}

}  // namespace

Status AutopilotOptions::Validate() const {
  const std::pair<double, const char*> positive[] = {{kp_pos, "kp_pos"},
                                                     {max_speed_xy, "max_speed_xy"},
                                                     {max_speed_z, "max_speed_z"},
                                                     {kp_vel_xy, "kp_vel_xy"},
                                                     {kp_vel_z, "kp_vel_z"},
                                                     {max_accel_xy, "max_accel_xy"},
                                                     {max_accel_z, "max_accel_z"},
                                                     {max_tilt_deg, "max_tilt_deg"},
                                                     {kp_att_rp, "kp_att_rp"},
                                                     {kp_att_yaw, "kp_att_yaw"},
                                                     {max_rate_rp, "max_rate_rp"},
                                                     {max_rate_yaw, "max_rate_yaw"},
                                                     {kp_rate_rp, "kp_rate_rp"},
                                                     {kp_rate_yaw, "kp_rate_yaw"},
                                                     {acceptance_radius_m, "acceptance_radius_m"},
                                                     {lookahead_s, "lookahead_s"},
                                                     {path_yaw_rate, "path_yaw_rate"},
                                                     {path_decel, "path_decel"}};
  for (const auto& [value, name] : positive) {
    if (Status s = Positive(value, name); !s.ok()) return s;
  }
  const std::pair<double, const char*> non_negative[] = {
      {ki_vel_xy, "ki_vel_xy"},
      {kd_vel_xy, "kd_vel_xy"},
      {ki_vel_z, "ki_vel_z"},
      {kd_vel_z, "kd_vel_z"},
      {integrator_limit, "integrator_limit"},
      {ki_rate_rp, "ki_rate_rp"},
      {kd_rate_rp, "kd_rate_rp"},
      {ki_rate_yaw, "ki_rate_yaw"},
      {rate_integrator_limit, "rate_integrator_limit"},
      {turn_radius_m, "turn_radius_m"}};
  for (const auto& [value, name] : non_negative) {
    if (Status s = NonNegative(value, name); !s.ok()) return s;
  }
  if (max_tilt_deg >= 80.0) return Status::Error("autopilot option max_tilt_deg must be < 80");
  return Status::Ok();
}

Autopilot::Autopilot(const QuadrotorParams& params, const AutopilotOptions& options)
    : params_(params), opt_(options) {}

void Autopilot::SetPath(std::vector<Waypoint> path) {
  path_ = std::move(path);
  active_wp_ = 0;
  if (path_.empty()) {
    mode_ = Mode::kHover;
    hover_latched_ = false;
    return;
  }
  mode_ = Mode::kPath;
  path_start_pending_ = true;
  have_prev_v_sp_ = false;
}

void Autopilot::SetVelocitySetpoint(const Vec3& v_world, double yaw_rad) {
  mode_ = Mode::kVelocity;
  v_sp_ = v_world;
  yaw_sp_ = yaw_rad;
}

void Autopilot::SetPositionSetpoint(const Vec3& p_world, double yaw_rad) {
  mode_ = Mode::kPosition;
  p_sp_ = p_world;
  yaw_sp_ = yaw_rad;
  have_prev_v_sp_ = false;  // the setpoint jumps: no derivative across it
}

std::array<double, 4> Autopilot::Update(const VehicleState& ego, double dt) {
  dt = std::max(dt, 1e-4);
  yaw_rate_ff_ = 0.0;
  const Vec3 v_sp = VelocitySetpoint(ego, dt);
  // Feed forward the rate of change of the autopilot's own velocity setpoint
  // (position law: -kp v while unsaturated; path: the centripetal
  // acceleration in turns): the velocity loop then does not lag behind its
  // guidance, and the integrator sees no transient error to wind up on. An
  // external velocity setpoint is a step, not a trajectory: no feed-forward.
  Vec3 a_ff_world = Vec3::Zero();
  if (mode_ != Mode::kVelocity && have_prev_v_sp_) {
    v_sp_dot_filtered_ += LowPassGain(dt) * ((v_sp - prev_v_sp_) / dt - v_sp_dot_filtered_);
    a_ff_world = v_sp_dot_filtered_;
  } else {
    v_sp_dot_filtered_.setZero();
  }
  prev_v_sp_ = v_sp;
  have_prev_v_sp_ = true;
  const Vec3 a_sp = VelocityLoop(v_sp, a_ff_world, ego, dt);

  // Thrust vector; the collective is its projection on the current thrust
  // axis, so a vehicle still tilting does not climb or sink (as PX4 does).
  const Vec3 f_sp_world = params_.mass_kg * (a_sp + kGravity * Vec3::UnitZ());
  const Vec3 z_body_world = ego.q_world_body * Vec3::UnitZ();
  const double collective_n =
      std::clamp(f_sp_world.dot(z_body_world), 0.0, 4.0 * params_.thrust_max_n);

  const Vec3 w_sp = AttitudeLoop(f_sp_world.normalized(), ego);
  const Vec3 torque_body = RateLoop(w_sp, ego, dt);
  prev_v_ = ego.v_world;
  prev_w_ = ego.w_body;
  have_prev_ = true;
  return MixQuadX(params_, collective_n, torque_body);
}

Vec3 Autopilot::VelocitySetpoint(const VehicleState& ego, double dt) {
  switch (mode_) {
    case Mode::kVelocity:
      return SaturateXyZ(v_sp_, opt_.max_speed_xy, opt_.max_speed_z);
    case Mode::kPath:
      return PathVelocity(ego, dt);
    case Mode::kHover:
      if (!hover_latched_) {
        p_sp_ = ego.p_world;
        yaw_sp_ = YawOf(ego.q_world_body);
        hover_latched_ = true;
      }
      break;
    case Mode::kPosition:
      break;
  }
  return PositionLaw(p_sp_, ego);
}

Vec3 Autopilot::PositionLaw(const Vec3& p_sp, const VehicleState& ego) const {
  return SaturateXyZ(opt_.kp_pos * (p_sp - ego.p_world), opt_.max_speed_xy, opt_.max_speed_z);
}

Vec3 Autopilot::PathVelocity(const VehicleState& ego, double dt) {
  if (path_start_pending_) {
    path_start_ = ego.p_world;
    yaw_sp_ = YawOf(ego.q_world_body);
    path_start_pending_ = false;
    if (opt_.turn_radius_m > 0) {
      // A path that starts in flight begins with a turn onto its first leg.
      std::vector<Waypoint> entry =
          EntryTurn(ego.p_world, ego.v_world, path_.front(), opt_.turn_radius_m);
      const Vec3 corner_start = entry.empty() ? path_start_ : entry.back().p_world;
      std::vector<Waypoint> rest = FilletCorners(corner_start, path_, opt_.turn_radius_m);
      entry.insert(entry.end(), rest.begin(), rest.end());
      path_ = std::move(entry);
    }
  }
  const int n = static_cast<int>(path_.size());
  auto leg_start = [&](int k) { return k == 0 ? path_start_ : path_[k - 1].p_world; };
  const Vec3& p = ego.p_world;

  // Next waypoint once inside the acceptance radius, or once past the end of
  // a leg that is not the last (pure pursuit cuts corners, so the radius
  // alone could be missed).
  while (active_wp_ < n) {
    const Vec3 a = leg_start(active_wp_), b = path_[active_wp_].p_world;
    const double len = (b - a).norm();
    const bool inside = (b - p).norm() < opt_.acceptance_radius_m;
    const bool passed = active_wp_ < n - 1 && len > 1e-9 && (p - a).dot(b - a) / len >= len;
    if (!inside && !passed) break;
    ++active_wp_;
  }
  if (active_wp_ >= n) {  // finished: hold the last waypoint
    p_sp_ = path_.back().p_world;
    return PositionLaw(p_sp_, ego);
  }

  // Carrot: the point a look-ahead distance further along the polyline than
  // the vehicle's projection on the active leg; flying at it gives smooth
  // corners and pulls the vehicle back onto the path.
  const double speed = path_[active_wp_].speed_mps;
  const Vec3 a = leg_start(active_wp_), b = path_[active_wp_].p_world;
  const double len = (b - a).norm();
  const double s = len > 1e-9 ? std::clamp((p - a).dot(b - a) / len, 0.0, len) : len;
  Vec3 from = len > 1e-9 ? Vec3(a + (b - a) * (s / len)) : b;
  double ahead = std::max(opt_.acceptance_radius_m, speed * opt_.lookahead_s);
  Vec3 carrot = path_.back().p_world;
  double left_m = (b - p).norm();  // distance still to fly, for the final stop
  for (int k = active_wp_; k < n; ++k) {
    const Vec3& to = path_[k].p_world;
    const double seg = (to - from).norm();
    if (k > active_wp_) left_m += seg;
    if (ahead >= 0.0 && ahead <= seg) {
      carrot = from + (to - from) * (ahead / std::max(seg, 1e-9));
      ahead = -1.0;  // found; keep summing the distance left
    } else if (ahead >= 0.0) {
      ahead -= seg;
    }
    from = to;
  }
  const Vec3 to_carrot = carrot - p;
  const Vec3 dir = to_carrot.norm() > 1e-6 ? Vec3(to_carrot.normalized()) : Vec3::Zero();
  // Cruise at the leg's speed; brake for the last waypoint at a constant
  // deceleration (v = sqrt(2 a d)), then let the position law finish.
  const double speed_cmd =
      std::min({speed, std::sqrt(2.0 * opt_.path_decel * left_m), opt_.kp_pos * left_m});
  const Vec3 v_sp = SaturateXyZ(speed_cmd * dir, opt_.max_speed_xy, opt_.max_speed_z);

  // Heading follows the direction of travel, rate limited and fed forward.
  if (v_sp.head<2>().norm() > kMinSpeedForHeading) {
    const double target = std::atan2(v_sp.y(), v_sp.x());
    const double max_step = opt_.path_yaw_rate * dt;
    const double step = std::clamp(WrapAngle(target - yaw_sp_), -max_step, max_step);
    yaw_sp_ = WrapAngle(yaw_sp_ + step);
    yaw_rate_ff_ = step / dt;
  }
  return v_sp;
}

Vec3 Autopilot::VelocityLoop(const Vec3& v_sp, const Vec3& a_ff_world, const VehicleState& ego,
                             double dt) {
  const Vec3 kp(opt_.kp_vel_xy, opt_.kp_vel_xy, opt_.kp_vel_z);
  const Vec3 ki(opt_.ki_vel_xy, opt_.ki_vel_xy, opt_.ki_vel_z);
  const Vec3 kd(opt_.kd_vel_xy, opt_.kd_vel_xy, opt_.kd_vel_z);
  const Vec3 e = v_sp - ego.v_world;
  // Derivative on the measurement: no kick when the setpoint jumps.
  const Vec3 v_dot = have_prev_ ? Vec3((ego.v_world - prev_v_) / dt) : Vec3::Zero();
  v_dot_filtered_ += LowPassGain(dt) * (v_dot - v_dot_filtered_);
  Vec3 a_drag = Vec3::Zero();
  if (opt_.drag_feedforward) {
    a_drag = (params_.drag_linear * v_sp + params_.drag_quadratic * v_sp.norm() * v_sp) /
             params_.mass_kg;
  }
  const Vec3 a =
      kp.cwiseProduct(e) + vel_integral_ - kd.cwiseProduct(v_dot_filtered_) + a_drag + a_ff_world;

  // Vertical first; the horizontal part gets what the tilt limit leaves.
  Vec3 a_sat = a;
  const double max_down = std::min(opt_.max_accel_z, (1.0 - kMinLiftFraction) * kGravity);
  a_sat.z() = std::clamp(a.z(), -max_down, opt_.max_accel_z);
  const double max_xy =
      std::min(opt_.max_accel_xy, (kGravity + a_sat.z()) * std::tan(DegToRad(opt_.max_tilt_deg)));
  const double a_xy = a.head<2>().norm();
  if (a_xy > max_xy) a_sat.head<2>() *= max_xy / a_xy;

  // Conditional integration: while an output is saturated, integrate only
  // errors that pull it back from the limit.
  Vec3 di = ki.cwiseProduct(e) * dt;
  if (a_xy > max_xy && e.head<2>().dot(a.head<2>()) > 0.0) di.head<2>().setZero();
  if (e.z() * (a.z() - a_sat.z()) > 0.0) di.z() = 0.0;
  vel_integral_ += di;
  const double i_xy = vel_integral_.head<2>().norm();
  if (i_xy > opt_.integrator_limit) vel_integral_.head<2>() *= opt_.integrator_limit / i_xy;
  vel_integral_.z() = std::clamp(vel_integral_.z(), -opt_.integrator_limit, opt_.integrator_limit);
  return a_sat;
}

Vec3 Autopilot::AttitudeLoop(const Vec3& z_world_sp, const VehicleState& ego) const {
  const Quat& q = ego.q_world_body;
  const Mat3 R_world_body = q.toRotationMatrix();
  const Vec3 z_world_body = R_world_body.col(2);

  // Desired attitude: thrust axis z_world_sp and the body x axis in the
  // vertical plane of the heading, so that its ZYX yaw is exactly yaw_sp_
  // whichever way the thrust leans.
  const Vec3 y_heading(-std::sin(yaw_sp_), std::cos(yaw_sp_), 0.0);
  Vec3 x_sp = y_heading.cross(z_world_sp);
  if (x_sp.norm() < 1e-6) x_sp = R_world_body.col(0);  // thrust horizontal: unreachable
  x_sp.normalize();
  Mat3 R_world_sp;
  R_world_sp.col(0) = x_sp;
  R_world_sp.col(1) = z_world_sp.cross(x_sp);
  R_world_sp.col(2) = z_world_sp;
  const Quat q_world_sp(R_world_sp);

  // Reduced attitude (PX4): the shortest rotation that aligns the thrust axes
  // is corrected with the roll/pitch gain, independent of the heading error...
  const Quat q_world_red = Quat::FromTwoVectors(z_world_body, z_world_sp) * q;
  const Quat q_body_red = Canonical(q.conjugate() * q_world_red);
  Vec3 w_sp = 2.0 * opt_.kp_att_rp * q_body_red.vec();
  // ...and the remaining rotation about the desired thrust axis (the heading)
  // with the lower yaw gain, so a large yaw error never delays levelling.
  const Quat q_red_sp = Canonical(q_world_red.conjugate() * q_world_sp);
  const double yaw_err = 2.0 * std::atan2(q_red_sp.z(), q_red_sp.w());
  const Mat3 R_body_world = R_world_body.transpose();
  w_sp += opt_.kp_att_yaw * yaw_err * (R_body_world * z_world_sp);
  w_sp += yaw_rate_ff_ * (R_body_world * Vec3::UnitZ());

  const double w_xy = w_sp.head<2>().norm();
  if (w_xy > opt_.max_rate_rp) w_sp.head<2>() *= opt_.max_rate_rp / w_xy;
  w_sp.z() = std::clamp(w_sp.z(), -opt_.max_rate_yaw, opt_.max_rate_yaw);
  return w_sp;
}

Vec3 Autopilot::RateLoop(const Vec3& w_sp, const VehicleState& ego, double dt) {
  const Vec3 kp(opt_.kp_rate_rp, opt_.kp_rate_rp, opt_.kp_rate_yaw);
  const Vec3 ki(opt_.ki_rate_rp, opt_.ki_rate_rp, opt_.ki_rate_yaw);
  const Vec3 kd(opt_.kd_rate_rp, opt_.kd_rate_rp, 0.0);
  const Vec3& w = ego.w_body;
  const Vec3 e = w_sp - w;
  const Vec3 w_dot = have_prev_ ? Vec3((w - prev_w_) / dt) : Vec3::Zero();
  w_dot_filtered_ += LowPassGain(dt) * (w_dot - w_dot_filtered_);
  const Vec3 alpha_sp = kp.cwiseProduct(e) + rate_integral_ - kd.cwiseProduct(w_dot_filtered_);
  rate_integral_ = (rate_integral_ + ki.cwiseProduct(e) * dt)
                       .cwiseMax(-opt_.rate_integrator_limit)
                       .cwiseMin(opt_.rate_integrator_limit);
  // Euler's equation with the nominal inertia: I alpha + w x I w.
  const Vec3 inertia(params_.ixx, params_.iyy, params_.izz);
  const Vec3 Iw = inertia.cwiseProduct(w);
  return inertia.cwiseProduct(alpha_sp) + w.cross(Iw);
}

std::array<double, 4> MixQuadX(const QuadrotorParams& params, double collective_n,
                               const Vec3& torque_body) {
  const double t_max = params.thrust_max_n;
  // Inverse of the allocation: rotor i at (x_i, y_i) with |x_i| = |y_i| = d
  // gives torque (y_i T, -x_i T, s_i k T); the columns are orthogonal, so
  // T_i = F/4 + (y_i tx - x_i ty) / (4 d^2) + s_i tz / (4 k).
  std::array<double, 4> rp{}, yaw{};
  for (int i = 0; i < 4; ++i) {
    const Vec3 r = RotorPositionBody(params, i);
    const double d2 = r.x() * r.x();
    rp[i] = (r.y() * torque_body.x() - r.x() * torque_body.y()) / (4.0 * d2);
    yaw[i] = kRotorYawSign[i] * torque_body.z() / (4.0 * params.yaw_moment_coeff_m);
  }
  // 1. Roll/pitch alone must fit in [0, t_max]; scaling keeps the torque
  // direction (no roll demand leaks into pitch).
  double rp_lo = *std::min_element(rp.begin(), rp.end());
  double rp_hi = *std::max_element(rp.begin(), rp.end());
  if (rp_hi - rp_lo > t_max) {
    const double scale = t_max / (rp_hi - rp_lo);
    for (double& x : rp) x *= scale;
    rp_lo *= scale;
    rp_hi *= scale;
  }
  // 2. Shift the collective so the roll/pitch differential stays intact.
  const double per_rotor = std::clamp(collective_n / 4.0, -rp_lo, t_max - rp_hi);
  // 3. Yaw gets whatever room is left.
  double yaw_scale = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double base = per_rotor + rp[i];
    if (yaw[i] > 0.0) yaw_scale = std::min(yaw_scale, (t_max - base) / yaw[i]);
    if (yaw[i] < 0.0) yaw_scale = std::min(yaw_scale, base / -yaw[i]);
  }
  yaw_scale = std::max(yaw_scale, 0.0);
  std::array<double, 4> thrust_n{};
  for (int i = 0; i < 4; ++i) {
    thrust_n[i] = std::clamp(per_rotor + rp[i] + yaw_scale * yaw[i], 0.0, t_max);
  }
  return thrust_n;
}

}  // namespace uavtb::sim
