// Low-level autopilot of one quadrotor: cascaded position -> velocity ->
// attitude -> body rate -> motor mixer, with saturation and anti-windup
// (the structure of PX4's multicopter position/attitude/rate controllers).
//
// It reads only the vehicle's own state (ego state). Two setpoint kinds:
// a waypoint path flown at a cruise speed (leaders, traffic), and velocity +
// yaw setpoints (what formation controllers command).
#pragma once

#include <array>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/sim/quadrotor.h"

namespace uavtb::sim {

struct AutopilotOptions {
  // Position loop (P) -> velocity setpoint.
  double kp_pos = 1.0;
  double max_speed_xy = 12.0, max_speed_z = 3.0;  // m/s
  // Velocity loop (PID) -> acceleration setpoint.
  double kp_vel_xy = 2.5, ki_vel_xy = 0.4, kd_vel_xy = 0.05;
  double kp_vel_z = 4.0, ki_vel_z = 1.0, kd_vel_z = 0.0;
  double max_accel_xy = 6.0;       // m/s^2
  double max_tilt_deg = 35.0;
  double integrator_limit = 3.0;   // m/s^2 of integral action (anti-windup)
  // Attitude loop (P on quaternion error) -> body rate setpoint.
  double kp_att_rp = 7.0, kp_att_yaw = 3.0;
  double max_rate_rp = 4.0, max_rate_yaw = 2.0;  // rad/s
  // Body rate loop (PID) -> angular acceleration -> torque.
  double kp_rate_rp = 0.15, ki_rate_rp = 0.05, kd_rate_rp = 0.003;
  double kp_rate_yaw = 0.3, ki_rate_yaw = 0.05;
  // Waypoint following.
  double acceptance_radius_m = 2.0;

  Status Validate() const;
};

struct Waypoint {
  Vec3 p_world;
  double speed_mps = 6.0;  // cruise speed on the leg towards this waypoint
};

class Autopilot {
 public:
  Autopilot(const QuadrotorParams& params, const AutopilotOptions& options);

  // Fly the path; the vehicle heads along each leg (yaw follows the path).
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
  QuadrotorParams params_;
  AutopilotOptions opt_;
  Mode mode_ = Mode::kHover;
  std::vector<Waypoint> path_;
  int active_wp_ = 0;
  Vec3 p_sp_ = Vec3::Zero();
  Vec3 v_sp_ = Vec3::Zero();
  double yaw_sp_ = 0.0;
  bool hover_latched_ = false;
  Vec3 vel_integral_ = Vec3::Zero();
  Vec3 prev_v_err_ = Vec3::Zero();
  Vec3 rate_integral_ = Vec3::Zero();
  Vec3 prev_rate_err_ = Vec3::Zero();
};

// Mixer: body torques (N m) and collective thrust (N) -> rotor thrusts,
// clamped to [0, thrust_max] preserving roll/pitch authority first.
std::array<double, 4> MixQuadX(const QuadrotorParams& params, double collective_n,
                               const Vec3& torque_body);

}  // namespace uavtb::sim
