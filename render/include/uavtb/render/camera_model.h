// Pinhole camera model shared by render and perception (no MuJoCo here).
//
// Camera frame follows OpenCV: x right, y down, z forward (optical axis).
// Pixel coordinates: (u, v) with (0, 0) the centre of the top-left pixel,
// so the principal point of a W x H image is ((W-1)/2, (H-1)/2).
// Intrinsics from MuJoCo's vertical field of view: fy = (H/2) / tan(fovy/2),
// square pixels (fx = fy).
#pragma once

#include <optional>

#include "uavtb/core/types.h"

namespace uavtb::render {

class CameraModel {
 public:
  CameraModel() = default;
  static CameraModel FromFovy(double fovy_deg, int width, int height);

  // Extrinsics: camera pose in the vehicle body frame.
  CameraModel& SetMount(const Vec3& p_body_cam, const Mat3& R_body_cam);

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double fovy_deg() const { return fovy_deg_; }
  const Vec3& p_body_cam() const { return p_body_cam_; }
  const Mat3& R_body_cam() const { return R_body_cam_; }

  // Projects a point in the camera frame; nullopt when behind the camera.
  std::optional<Vec2> Project(const Vec3& p_cam) const;
  // The point at depth z (metres along the optical axis) through pixel uv.
  Vec3 Unproject(const Vec2& uv, double z) const;
  // Unit ray through pixel uv in the camera frame.
  Vec3 Ray(const Vec2& uv) const;
  bool InImage(const Vec2& uv) const;

 private:
  double fx_ = 0, fy_ = 0, cx_ = 0, cy_ = 0, fovy_deg_ = 0;
  int width_ = 0, height_ = 0;
  Vec3 p_body_cam_ = Vec3::Zero();
  Mat3 R_body_cam_ = Mat3::Identity();
};

// Rotation from a mount's roll/pitch/yaw (see sim::CameraMount) to R_body_cam
// in the OpenCV camera convention: sim::CameraMountRotation(rpy_deg) times the
// OpenCV camera axes in the mount frame. Zero rpy: optical axis body +x, image
// right body -y, image down body -z. Equals the MJCF camera's orientation
// sim::CameraQuatInBody(rpy_deg) * diag(1, -1, -1).
Mat3 MountRotation(const Vec3& rpy_deg);

}  // namespace uavtb::render
