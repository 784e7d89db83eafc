// Formation controller: keeps the follower at an offset expressed in the
// estimated leader's heading frame, from estimates alone (no ground truth).
//
//   p_leader = p_est + int_0^age Rz(w tau) v_est dtau,  v_leader = Rz(w age) v_est,
//   psi = psi_f + omega * age,  w = heading_rate_ff * omega
//              (the estimate brought from its stamp to `now` along the arc the
//              turning leader flies, age <= max_extrapolation_s)
//   p_des = p_leader + Rz(psi) * offset
//   v_des = v_leader + heading_rate_ff * omega * z x (Rz(psi) * offset)
//              (velocity of the desired point; psi_f and omega, the leader's
//              heading and heading rate, from a critically damped alpha-beta
//              tracker of the estimates' headings with time constant
//              heading_rate_tau_s; psi_f turns at most max_heading_rate)
//   v_cmd = kff * v_des + kp * e + ki * ∫e + kd * de/dt,  e = p_des - p_follower
//   de/dt = v_des - v_follower (from filtered estimates and the ego velocity,
//           never a difference of the noisy position estimate)
//   yaw_cmd = bearing from follower to the estimated leader (keeps it in view),
//             or with a gimbal (YawMode::kLeaderHeading) the follower's own
//             course beside its leader's track, the leader's heading psi
//             straight behind it
//
// The omega term matters with a long trailing offset: at 20 m, a leader
// turning at 15 deg/s moves the desired point sideways at 5 m/s, which the
// leader's velocity alone does not predict.
//
// Modes: following while the leader is tracked; coasting on the tracker's
// prediction (the integrator is frozen: no new information); lost behaviour
// (declared): when the track is lost, hold the last velocity command for
// `lost_hold_s`, then hover (zero velocity, yaw held). If no command was ever
// issued, the lost behaviour is hover at the current yaw straight away.
// Anti-windup: the integral is clamped to `integrator_limit` of action per
// axis and is not integrated while the command it feeds is saturated.
#pragma once

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"

namespace uavtb::control {

struct FormationOptions {
  Vec3 offset_leader_frame = Vec3(-20.0, 0.0, 0.0);  // metres: behind the leader
  double kp = 0.6, ki = 0.02, kd = 0.1;
  double kff = 1.0;               // feed-forward weight of v_des
  double integrator_limit = 2.0;  // m/s of integral action
  double max_speed = 12.0;        // m/s, horizontal
  double max_climb = 3.0;         // m/s
  double lost_hold_s = 2.0;
  // The estimate is at most this far extrapolated to `now` (it is held
  // between frames and arrives after the pipeline's latency).
  double max_extrapolation_s = 0.5;
  // Weight of the heading-rate term of the desired point's velocity
  // (omega x offset: 7 m/s for a 20 m offset at 20 deg/s), and the time
  // constant of the heading-rate filter.
  double heading_rate_ff = 1.0;
  double heading_rate_tau_s = 0.3;
  // Heading differences faster than this (rad/s) are estimate jumps, not
  // turns, and are skipped; below heading_rate_min_speed (m/s) of leader
  // speed the rate is taken as zero.
  double max_heading_rate = 1.0;
  double heading_rate_min_speed = 3.0;
  Status Validate() const;
};

enum class FormationMode { kFollowing, kCoasting, kLostHold, kLostHover };
const char* FormationModeName(FormationMode m);

// Where the follower points its nose: at the leader, which keeps it in a
// fixed forward camera; or, when a gimbal keeps the camera on the leader
// (YawMode::kLeaderHeading), along the follower's own course (its ego
// velocity, at least heading_rate_min_speed) when it flies beside its
// leader's track (|offset y| >= 1 m), and along the leader's heading psi
// (filtered, as the offset's frame) straight behind it or slower.
// A follower that faces its leader flies crabbed beside a lateral offset,
// and whoever follows it sees it turned; one whose nose keeps the
// formation heading turns its nose 2 to 4 s before its course, which in a
// turn first swings against it, and a follower of it keys on that course:
// it sees the nose turn long before the course it estimates does
// (six_vehicle_topology with a 40 m turn radius, turn_detection_delay_s
// 4.20 s; 0.84 s with the nose along the course). Straight behind its
// leader a nose along the course swung 30 to 60 degrees each way in every
// turn and lost the leader (leader_radio_vision, max error 232 m), so
// there it keeps psi.
enum class YawMode { kFaceLeader, kLeaderHeading };

struct FormationInput {
  Tick now = 0;
  perception::LeaderEstimate leader;  // latest available estimate (zero-order hold)
  VehicleState ego;                   // follower's own state
  YawMode yaw = YawMode::kFaceLeader;
};

struct VelocityCommand {
  Tick stamp = 0;
  Vec3 v_world = Vec3::Zero();
  double yaw_rad = 0;
  FormationMode mode = FormationMode::kLostHover;
  Vec3 error_world = Vec3::Zero();  // p_des - p_follower as estimated
};

// Controller state, owned by the runner (STYLE.md: Drake habit).
struct FormationState {
  Vec3 integral = Vec3::Zero();    // ∫e dt, m·s
  Vec3 prev_error = Vec3::Zero();  // error of the last following/coasting command
  bool has_prev = false;
  Tick lost_since = -1;  // first tick the track was seen lost; -1 when not lost
  VelocityCommand last;  // last following/coasting command (held when lost)
  bool has_last = false;
  double leader_heading = 0;       // filtered, rad: the offset's frame
  double leader_heading_rate = 0;  // filtered, rad/s
  bool leader_heading_known = false;  // false: the next estimate starts the filter
  Tick prev_leader_stamp = -1;  // stamp of the last estimate seen; -1 none
};

VelocityCommand ComputeFormation(const FormationOptions& options, const FormationInput& input,
                                 FormationState& state, double dt);

}  // namespace uavtb::control
