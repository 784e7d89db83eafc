// Low-level autopilot of one quadrotor: cascaded position -> velocity ->
// attitude -> body rate -> motor mixer, with saturation and anti-windup
// (the structure of PX4's multicopter position/attitude/rate controllers).
//
// It reads only the vehicle's own state (ego state). Two setpoint kinds:
// a waypoint path flown at a cruise speed (leaders, traffic), and velocity +
// yaw setpoints (what formation controllers command).
//
// Loops and units:
//   position P:      v_sp = kp_pos (p_sp - p)                         [1/s]
//   velocity PID:    a_sp = kp e_v + ki ∫e_v - kd dv/dt + a_drag(v_sp) + a_ff
//                    [1/s, 1/s², -]; a_drag: the nominal drag of QuadrotorParams
//                    at the setpoint velocity, fed forward so the integrator
//                    only trims; a_ff = d(v_sp)/dt of the autopilot's own
//                    guidance (position law, path), none for external v_sp
//   thrust vector:   F = m (a_sp + g z), tilt limited, yaw from the setpoint
//   attitude P:      reduced attitude first (tilt error, kp_att_rp), then yaw
//                    about the thrust axis (kp_att_yaw)                [1/s]
//   body-rate PID:   alpha_sp = kp e_w + ki ∫e_w - kd dw/dt            [1/s, 1/s², -]
//                    torque = I alpha_sp + w x I w with the nominal inertia
//   mixer:           MixQuadX
#pragma once

#include <array>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/sim/quadrotor.h"

namespace uavtb::sim {

struct AutopilotOptions {
  // Position loop (P) -> velocity setpoint.
  double kp_pos = 1.2;
  double max_speed_xy = 12.0, max_speed_z = 3.0;  // m/s
  // Velocity loop (PID) -> acceleration setpoint.
  double kp_vel_xy = 3.0, ki_vel_xy = 0.6, kd_vel_xy = 0.0;
  double kp_vel_z = 5.0, ki_vel_z = 2.0, kd_vel_z = 0.0;
  double max_accel_xy = 6.0;  // m/s^2
  double max_accel_z = 4.0;   // m/s^2, up and down
  double max_tilt_deg = 35.0;
  double integrator_limit = 3.0;  // m/s^2 of integral action (anti-windup)
  bool drag_feedforward = true;   // feed the nominal drag at v_sp forward
  // Attitude loop (P on quaternion error) -> body rate setpoint.
  double kp_att_rp = 6.0, kp_att_yaw = 3.0;
  double max_rate_rp = 4.0, max_rate_yaw = 2.0;  // rad/s
  // Body rate loop (PID) -> angular acceleration -> torque (nominal inertia).
  double kp_rate_rp = 18.0, ki_rate_rp = 10.0, kd_rate_rp = 0.1;
  double kp_rate_yaw = 8.0, ki_rate_yaw = 4.0;
  double rate_integrator_limit = 5.0;  // rad/s^2 of integral action
  // Waypoint following.
  double acceptance_radius_m = 2.0;
  double lookahead_s = 1.0;    // carrot distance = cruise speed * lookahead_s
  double path_yaw_rate = 0.8;  // rad/s, heading change rate along the path
  double path_decel = 2.0;     // m/s^2, braking for the last waypoint
  // Corners of a path are replaced by circular arcs of this radius (a
  // coordinated turn, as a fixed-rate turn of a real leader); 0 keeps them sharp.
  double turn_radius_m = 0.0;

  Status Validate() const;
};

struct Waypoint {
  Vec3 p_world;
  double speed_mps = 6.0;  // cruise speed on the leg towards this waypoint
};

class Autopilot {
 public:
  Autopilot(const QuadrotorParams& params, const AutopilotOptions& options);

  // Fly the path from wherever the vehicle is at the next Update; the vehicle
  // heads along each leg (yaw follows the path) and holds the last waypoint.
  void SetPath(std::vector<Waypoint> path);
  // Track a world-frame velocity and a yaw (used by formation controllers).
  void SetVelocitySetpoint(const Vec3& v_world, double yaw_rad);
  // Hold a position with a given yaw.
  void SetPositionSetpoint(const Vec3& p_world, double yaw_rad);

  // One control step of dt seconds: rotor thrusts in newtons.
  std::array<double, 4> Update(const VehicleState& ego, double dt);

  // Index of the waypoint currently flown to; path size when finished.
  int active_waypoint() const { return active_wp_; }

 private:
  enum class Mode { kHover, kPath, kVelocity, kPosition };

  // Velocity setpoint (world) of the current mode; may update yaw_sp_ and
  // yaw_rate_ff_.
  Vec3 VelocitySetpoint(const VehicleState& ego, double dt);
  Vec3 PathVelocity(const VehicleState& ego, double dt);
  // P law towards p_sp, saturated.
  Vec3 PositionLaw(const Vec3& p_sp, const VehicleState& ego) const;
  // Velocity PID -> saturated acceleration setpoint (world).
  Vec3 VelocityLoop(const Vec3& v_sp, const Vec3& a_ff_world, const VehicleState& ego, double dt);
  // Attitude P -> body rate setpoint, from the desired thrust direction.
  Vec3 AttitudeLoop(const Vec3& z_world_sp, const VehicleState& ego) const;
  // Rate PID -> body torque.
  Vec3 RateLoop(const Vec3& w_sp, const VehicleState& ego, double dt);

  QuadrotorParams params_;
  AutopilotOptions opt_;
  Mode mode_ = Mode::kHover;
  std::vector<Waypoint> path_;
  int active_wp_ = 0;
  bool path_start_pending_ = false;
  Vec3 path_start_ = Vec3::Zero();
  Vec3 p_sp_ = Vec3::Zero();
  Vec3 v_sp_ = Vec3::Zero();
  double yaw_sp_ = 0.0;
  double yaw_rate_ff_ = 0.0;
  bool have_prev_v_sp_ = false;
  Vec3 prev_v_sp_ = Vec3::Zero();
  Vec3 v_sp_dot_filtered_ = Vec3::Zero();
  bool hover_latched_ = false;
  bool have_prev_ = false;  // previous measurements valid for derivatives
  Vec3 vel_integral_ = Vec3::Zero();
  Vec3 prev_v_ = Vec3::Zero();
  Vec3 rate_integral_ = Vec3::Zero();
  Vec3 prev_w_ = Vec3::Zero();
  Vec3 w_dot_filtered_ = Vec3::Zero();
  Vec3 v_dot_filtered_ = Vec3::Zero();
};

// Replaces each corner of the polyline start -> path[0] -> path[1] ... by a
// circular arc of `radius_m` in the horizontal plane (altitude interpolated),
// sampled every `max_step_deg`; the radius shrinks where a leg is too short to
// hold both tangent points. Arc points take the speed of the corner waypoint.
std::vector<Waypoint> FilletCorners(const Vec3& start, const std::vector<Waypoint>& path,
                                    double radius_m, double max_step_deg = 5.0);

// Arc that turns a vehicle at `p_world` moving with `v_world` onto a course
// toward `target` at `radius_m` (a Dubins turn-then-straight entry), sampled
// every `max_step_deg`; empty when the vehicle is slow (< 1 m/s) or already
// heads at the target. Used when a path starts in flight (path changes).
std::vector<Waypoint> EntryTurn(const Vec3& p_world, const Vec3& v_world, const Waypoint& target,
                                double radius_m, double max_step_deg = 5.0);

// Mixer: body torques (N m) and collective thrust (N) -> rotor thrusts,
// clamped to [0, thrust_max]. Priority when the rotors saturate: roll/pitch
// first (scaled down only if they alone do not fit), then collective (shifted
// to keep roll/pitch authority), then yaw (scaled down to what is left).
std::array<double, 4> MixQuadX(const QuadrotorParams& params, double collective_n,
                               const Vec3& torque_body);

}  // namespace uavtb::sim
