// The camera's pose in the world at exposure, from the vehicle's own
// navigation estimate and the camera's mount: p_world = p_ego + R_world_body
// (p_body_cam + R_body_cam p_cam). Shared by the tracker (measurements to
// the world) and the pipelines' priors (the expected target into the image).
#pragma once

#include "uavtb/core/types.h"
#include "uavtb/render/camera_model.h"

namespace uavtb::perception {

struct CameraPose {
  Mat3 R_world_cam;
  Vec3 p_world_cam;
  // A world point in the camera frame (z along the optical axis).
  Vec3 ToCamera(const Vec3& p_world) const { return R_world_cam.transpose() * (p_world - p_world_cam); }
};

inline CameraPose CameraPoseOf(const render::CameraModel& camera, const VehicleState& ego) {
  const Mat3 R_world_body = ego.q_world_body.normalized().toRotationMatrix();
  return {R_world_body * camera.R_body_cam(), ego.p_world + R_world_body * camera.p_body_cam()};
}

}  // namespace uavtb::perception
