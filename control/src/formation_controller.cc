// Formation controller (see the header for the law and the declared modes).
//
// Derivative term: with e = p_des - p_follower, de/dt = dp_des/dt -
// v_follower. Differencing e would differentiate the estimate's range noise
// (tens of centimetres per frame at 20 m) and kick on every
// re-initialisation; dp_des/dt is instead built from the tracker's filtered
// velocity and the filtered heading rate (v_des), and v_follower is the
// clean ego velocity.
//
// Anti-windup: clamping plus conditional integration (Astrom & Hagglund,
// "Advanced PID Control", 2006, ch. 3, integrator windup): an axis group (horizontal,
// vertical) keeps a new integral only if its command is unsaturated or the
// new integral is smaller in magnitude.
#include "uavtb/control/formation_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "uavtb/core/frames.h"

namespace uavtb::control {
namespace {

// Horizontal speed and climb limits; returns which groups were limited.
struct Saturated {
  bool xy = false, z = false;
};

Saturated Saturate(const FormationOptions& o, Vec3& v) {
  Saturated s;
  const double speed_xy = v.head<2>().norm();
  if (speed_xy > o.max_speed) {
    v.head<2>() *= o.max_speed / speed_xy;
    s.xy = true;
  }
  if (std::abs(v.z()) > o.max_climb) {
    v.z() = std::copysign(o.max_climb, v.z());
    s.z = true;
  }
  return s;
}

// Per-axis clamp so that |ki * integral| <= integrator_limit.
Vec3 ClampIntegral(const FormationOptions& o, const Vec3& integral) {
  if (o.ki <= 0) return Vec3::Zero();
  const double limit = o.integrator_limit / o.ki;
  return integral.cwiseMax(-limit).cwiseMin(limit);
}

Status NonNegative(const char* name, double v) {
  if (v >= 0 && std::isfinite(v)) return Status::Ok();
  return Status::Error(std::string("formation: ") + name + " must be >= 0, got " +
                       std::to_string(v));
}

VelocityCommand LostCommand(const FormationOptions& o, const FormationInput& in,
                            FormationState& st) {
  if (st.lost_since < 0) {
    st.lost_since = in.now;
    st.integral.setZero();  // the error it integrated no longer applies
    st.has_prev = false;
    st.leader_heading_rate = 0;
    st.leader_heading_known = false;
    st.prev_leader_stamp = -1;
    if (!st.has_last) st.last.yaw_rad = YawOf(in.ego.q_world_body);
  }
  VelocityCommand cmd;
  cmd.stamp = in.now;
  const bool hold = st.has_last && in.now - st.lost_since < FromSeconds(o.lost_hold_s);
  cmd.mode = hold ? FormationMode::kLostHold : FormationMode::kLostHover;
  cmd.v_world = hold ? st.last.v_world : Vec3::Zero();
  cmd.yaw_rad = st.last.yaw_rad;
  return cmd;
}

// The leader's heading psi and heading rate omega from successive
// estimates: a critically damped alpha-beta tracker with time constant
// tau = heading_rate_tau_s (gains 2 dt / tau and dt / tau^2 on the
// residual against psi + omega dt), which follows a steady turn without lag
// and passes the estimate's heading noise (~2 deg rms at 15 Hz on a leader
// 35 deg off the line of sight, from range noise along it) only up to
// ~1 / tau. The offset swings with psi and omega x offset feeds forward, so
// with an 18 to 22 m offset every degree of heading noise moves the desired
// point by ~0.35 m, and differencing the raw heading over one frame turned
// it into metres per second of command noise, and the followers' courses,
// which their own followers key on, with it (six_vehicle_topology).
// A residual that the formation could not turn through in
// kJumpHorizon_s at max_heading_rate is a jump of the estimate (a held
// heading starting to follow the velocity, or one read from the noise of a
// track just started on a hovering leader), not a turn; below
// heading_rate_min_speed the heading is too uncertain to differentiate.
// Either way omega is 0 and psi slews towards the estimate's heading at
// max_heading_rate, the fastest the formation's frame turns: a follower
// that snapped its offset round to a heading read from noise (a hovering
// leader's "heading" of -160 deg, six_vehicle_topology, v6 at 0.2 s) flew
// off and turned its camera away. The first estimate, and the first after
// a gap of more than max_extrapolation_s, start psi at its heading.
constexpr double kJumpHorizon_s = 1.0;

void UpdateHeading(const FormationOptions& o, const perception::LeaderEstimate& leader,
                   FormationState& st) {
  if (leader.stamp == st.prev_leader_stamp) return;
  const double dt_s = ToSeconds(leader.stamp - st.prev_leader_stamp);
  st.prev_leader_stamp = leader.stamp;
  if (!(st.leader_heading_known && dt_s > 0 && dt_s <= o.max_extrapolation_s)) {
    st.leader_heading = leader.heading_rad;
    st.leader_heading_rate = 0;
    st.leader_heading_known = true;
    return;
  }
  const double predicted = st.leader_heading + st.leader_heading_rate * dt_s;
  const double residual = WrapAngle(leader.heading_rad - predicted);
  const bool fast = leader.v_world.head<2>().norm() >= o.heading_rate_min_speed;
  if (fast && std::abs(residual) <= o.max_heading_rate * kJumpHorizon_s) {
    const double tau = std::max(o.heading_rate_tau_s, 1e-6);
    st.leader_heading = WrapAngle(predicted + std::min(1.0, 2.0 * dt_s / tau) * residual);
    st.leader_heading_rate += dt_s / (tau * tau) * residual;
    return;
  }
  const double step = o.max_heading_rate * dt_s;
  st.leader_heading = WrapAngle(
      st.leader_heading +
      std::clamp(WrapAngle(leader.heading_rad - st.leader_heading), -step, step));
  st.leader_heading_rate = 0;
}

// Where a leader moving at v, its velocity turning at omega (rad/s, about
// z), is after t seconds: the integral of Rz(omega tau) v over [0, t], a
// circular arc (a straight line for omega = 0).
Vec3 TurningDisplacement(const Vec3& v, double omega, double t) {
  const double angle = omega * t;
  if (std::abs(angle) < 1e-9) return v * t;
  const double s = std::sin(angle) / omega, c = (1.0 - std::cos(angle)) / omega;
  return Vec3(s * v.x() - c * v.y(), c * v.x() + s * v.y(), v.z() * t);
}

// Nose of a follower with a gimbal (YawMode::kLeaderHeading; the header
// says why): its own course beside its leader's track, psi straight behind
// it or below heading_rate_min_speed. The formation heading and the course
// differ by the kinematic swing of the offset in a turn, up to 30 degrees.
constexpr double kBesideTrack_m = 1.0;

double GimballedYaw(const FormationOptions& o, const VehicleState& ego, double heading) {
  const Vec2 v_own = ego.v_world.head<2>();
  const bool beside = std::abs(o.offset_leader_frame.y()) >= kBesideTrack_m;
  if (beside && v_own.norm() >= o.heading_rate_min_speed) return std::atan2(v_own.y(), v_own.x());
  return WrapAngle(heading);
}

}  // namespace

const char* FormationModeName(FormationMode m) {
  switch (m) {
    case FormationMode::kFollowing:
      return "following";
    case FormationMode::kCoasting:
      return "coasting";
    case FormationMode::kLostHold:
      return "lost_hold";
    case FormationMode::kLostHover:
      return "lost_hover";
  }
  return "unknown";
}

VelocityCommand ComputeFormation(const FormationOptions& options, const FormationInput& input,
                                 FormationState& state, double dt) {
  const perception::LeaderEstimate& leader = input.leader;
  if (leader.state == perception::TrackState::kLost) return LostCommand(options, input, state);
  state.lost_since = -1;

  VelocityCommand cmd;
  cmd.stamp = input.now;
  cmd.mode = leader.state == perception::TrackState::kTracked ? FormationMode::kFollowing
                                                              : FormationMode::kCoasting;
  UpdateHeading(options, leader, state);
  // The estimate describes the leader at its stamp; bring it to now.
  const double age_s =
      std::clamp(ToSeconds(input.now - leader.stamp), 0.0, options.max_extrapolation_s);
  // Turn anticipation: over the age the leader's velocity keeps turning at
  // the estimated heading rate (weighted as the feed-forward below), so the
  // leader is brought to now along an arc and its velocity turned with it.
  const double turn_rate = options.heading_rate_ff * state.leader_heading_rate;
  const Vec3 p_leader = leader.p_world + TurningDisplacement(leader.v_world, turn_rate, age_s);
  const Vec3 v_leader = RotZ(turn_rate * age_s) * leader.v_world;
  const double heading = state.leader_heading + state.leader_heading_rate * age_s;
  const Vec3 offset_world = RotZ(heading) * options.offset_leader_frame;
  const Vec3 p_des = p_leader + offset_world;
  const Vec3 e = p_des - input.ego.p_world;
  // Velocity of the desired point: the leader's, plus the offset swinging
  // with the heading rate (omega z x offset).
  const Vec3 v_des = v_leader + options.heading_rate_ff * state.leader_heading_rate *
                                    Vec3(-offset_world.y(), offset_world.x(), 0.0);
  const Vec3 e_dot = v_des - input.ego.v_world;

  auto command = [&](const Vec3& integral) {
    return Vec3(options.kff * v_des + options.kp * e + options.ki * integral + options.kd * e_dot);
  };
  if (cmd.mode == FormationMode::kFollowing && dt > 0) {
    const Vec3 candidate = ClampIntegral(options, state.integral + e * dt);
    Vec3 v = command(candidate);
    const Saturated sat = Saturate(options, v);
    if (!sat.xy || candidate.head<2>().norm() < state.integral.head<2>().norm()) {
      state.integral.head<2>() = candidate.head<2>();
    }
    if (!sat.z || std::abs(candidate.z()) < std::abs(state.integral.z())) {
      state.integral.z() = candidate.z();
    }
  }
  cmd.v_world = command(state.integral);
  Saturate(options, cmd.v_world);

  // Yaw towards the leader keeps it in the forward camera; too close for a
  // meaningful bearing, keep the previous yaw.
  const Vec3 to_leader = p_leader - input.ego.p_world;
  if (input.yaw == YawMode::kLeaderHeading) {
    cmd.yaw_rad = GimballedYaw(options, input.ego, heading);
  } else if (to_leader.head<2>().norm() > 0.5) {
    cmd.yaw_rad = std::atan2(to_leader.y(), to_leader.x());
  } else {
    cmd.yaw_rad = state.has_last ? state.last.yaw_rad : YawOf(input.ego.q_world_body);
  }
  cmd.error_world = e;

  state.prev_error = e;
  state.has_prev = true;
  state.last = cmd;
  state.has_last = true;
  return cmd;
}

Status FormationOptions::Validate() const {
  if (!offset_leader_frame.allFinite()) {
    return Status::Error("formation: offset_leader_frame must be finite");
  }
  for (const auto& [name, value] : {std::pair{"kp", kp},
                                    {"ki", ki},
                                    {"kd", kd},
                                    {"kff", kff},
                                    {"integrator_limit", integrator_limit},
                                    {"lost_hold_s", lost_hold_s},
                                    {"max_extrapolation_s", max_extrapolation_s},
                                    {"heading_rate_ff", heading_rate_ff},
                                    {"heading_rate_tau_s", heading_rate_tau_s},
                                    {"max_heading_rate", max_heading_rate},
                                    {"heading_rate_min_speed", heading_rate_min_speed}}) {
    if (Status s = NonNegative(name, value); !s.ok()) return s;
  }
  if (!(max_speed > 0)) {
    return Status::Error("formation: max_speed must be > 0, got " + std::to_string(max_speed));
  }
  if (!(max_climb > 0)) {
    return Status::Error("formation: max_climb must be > 0, got " + std::to_string(max_climb));
  }
  return Status::Ok();
}

}  // namespace uavtb::control
