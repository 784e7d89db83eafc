// Frames-of-reference helpers: angles, yaw, roll-pitch-yaw conversions.
#pragma once

#include "uavtb/core/types.h"

namespace uavtb {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
double WrapAngle(double rad);

// Yaw (heading about world z) of a body orientation, ZYX convention.
double YawOf(const Quat& q_world_body);

// q = Rz(yaw) * Ry(pitch) * Rx(roll).
Quat QuatFromRpy(double roll, double pitch, double yaw);
Vec3 RpyFromQuat(const Quat& q);  // (roll, pitch, yaw)

inline Mat3 RotZ(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }

}  // namespace uavtb
