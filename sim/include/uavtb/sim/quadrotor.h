// Quadrotor parameters: an X-configuration multirotor of about 1.3 kg.
// Rotor i sits at (±arm/√2, ±arm/√2) in the body frame (FLU); rotors 0..3 are
// front-left, rear-left, rear-right, front-right. Diagonal rotors spin the same
// way, so the yaw reaction torque of rotor i is kRotorYawSign[i]·k·T_i about
// body +z (gear "0 0 1 0 0 ±k", as MuJoCo Menagerie's Skydio X2 does).
#pragma once

#include <array>
#include <cmath>

#include "uavtb/core/types.h"

namespace uavtb::sim {

struct QuadrotorParams {
  double mass_kg = 1.3;
  double arm_m = 0.225;                // centre to rotor axis (450 mm diagonal)
  double rotor_radius_m = 0.127;       // 10-inch propellers
  double thrust_max_n = 8.0;           // per rotor (≈2.5:1 thrust-to-weight)
  double motor_tau_s = 0.03;           // first-order motor lag
  double yaw_moment_coeff_m = 0.0201;  // k: reaction torque per newton of thrust
  double drag_linear = 0.10;           // N per (m/s), each axis
  double drag_quadratic = 0.04;        // N per (m/s)^2, along the velocity
  // Inertia about the centre of mass (kg m^2), diagonal. The vehicle template
  // writes mass and inertia into the root body's <inertial>, so the compiled
  // model and the autopilot's nominal model agree (typical of a 450 mm frame).
  double ixx = 0.0125, iyy = 0.0125, izz = 0.022;
};

// Spin-direction sign of each rotor's reaction torque (FL, RL, RR, FR).
inline constexpr std::array<double, 4> kRotorYawSign = {+1.0, -1.0, +1.0, -1.0};

// Rotor i's axis in the body frame, at z = 0: the template puts the hubs a few
// centimetres above the centre of mass, which changes no moment of a thrust
// along body z.
inline Vec3 RotorPositionBody(const QuadrotorParams& params, int i) {
  static constexpr std::array<double, 4> kSignX = {+1.0, -1.0, -1.0, +1.0};
  static constexpr std::array<double, 4> kSignY = {+1.0, +1.0, -1.0, -1.0};
  const double d = params.arm_m / std::sqrt(2.0);
  return Vec3(kSignX[i] * d, kSignY[i] * d, 0.0);
}

}  // namespace uavtb::sim
