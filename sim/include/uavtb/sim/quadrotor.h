// Quadrotor parameters: an X-configuration multirotor of about 1.3 kg.
// Rotor i sits at (±arm/√2, ±arm/√2) in the body frame; rotors 0..3 are
// front-left, rear-left, rear-right, front-right; spin directions alternate so
// the yaw reaction torque is ±k·T (gear "0 0 1 0 0 ±k", as MuJoCo Menagerie's
// Skydio X2 does).
#pragma once

namespace uavtb::sim {

struct QuadrotorParams {
  double mass_kg = 1.3;
  double arm_m = 0.225;               // centre to rotor axis (450 mm diagonal)
  double rotor_radius_m = 0.127;      // 10-inch propellers
  double thrust_max_n = 8.0;          // per rotor (≈2.5:1 thrust-to-weight)
  double motor_tau_s = 0.03;          // first-order motor lag
  double yaw_moment_coeff_m = 0.0201; // k: reaction torque per newton of thrust
  double drag_linear = 0.10;          // N per (m/s), each axis
  double drag_quadratic = 0.04;       // N per (m/s)^2, along the velocity
  // Inertia of the assembled body (kg m^2), diagonal, as compiled from the
  // template's geoms; the autopilot uses these nominal values.
  double ixx = 0.0125, iyy = 0.0125, izz = 0.022;
};

}  // namespace uavtb::sim
