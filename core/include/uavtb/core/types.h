// Eigen aliases and the ego state a vehicle's own navigation provides.
//
// Frames: world is ENU-like with z up (MuJoCo's), body is FLU (x forward,
// y left, z up). Names carry frames: p_world_body, R_world_body, v_world.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "uavtb/core/tick.h"

namespace uavtb {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// What a vehicle's own flight controller knows about itself (IMU/GNSS).
// Ego state, never ground truth about another object.
struct VehicleState {
  Tick stamp = 0;
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
  Quat q_world_body = Quat::Identity();
  Vec3 w_body = Vec3::Zero();  // body angular rate, rad/s
};

}  // namespace uavtb
