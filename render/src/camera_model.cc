#include "uavtb/render/camera_model.h"

#include <cmath>

#include "uavtb/core/frames.h"
#include "uavtb/sim/world.h"

namespace uavtb::render {

CameraModel CameraModel::FromFovy(double fovy_deg, int width, int height) {
  CameraModel model;
  model.width_ = width;
  model.height_ = height;
  model.fovy_deg_ = fovy_deg;
  // MuJoCo's frustum spans the vertical field of view over the full image
  // height (pixel edges 0..H) with square pixels and the optical axis through
  // the image centre, i.e. pixel-centre coordinate (W-1)/2, (H-1)/2.
  model.fy_ = 0.5 * height / std::tan(0.5 * DegToRad(fovy_deg));
  model.fx_ = model.fy_;
  model.cx_ = 0.5 * (width - 1);
  model.cy_ = 0.5 * (height - 1);
  return model;
}

CameraModel& CameraModel::SetMount(const Vec3& p_body_cam, const Mat3& R_body_cam) {
  p_body_cam_ = p_body_cam;
  R_body_cam_ = R_body_cam;
  return *this;
}

std::optional<Vec2> CameraModel::Project(const Vec3& p_cam) const {
  if (!(p_cam.z() > 0.0)) return std::nullopt;
  return Vec2(fx_ * p_cam.x() / p_cam.z() + cx_, fy_ * p_cam.y() / p_cam.z() + cy_);
}

Vec3 CameraModel::Unproject(const Vec2& uv, double z) const {
  return Vec3((uv.x() - cx_) / fx_ * z, (uv.y() - cy_) / fy_ * z, z);
}

Vec3 CameraModel::Ray(const Vec2& uv) const { return Unproject(uv, 1.0).normalized(); }

bool CameraModel::InImage(const Vec2& uv) const {
  // Pixel (i, j) covers [i - 0.5, i + 0.5) x [j - 0.5, j + 0.5).
  return uv.x() >= -0.5 && uv.x() < width_ - 0.5 && uv.y() >= -0.5 && uv.y() < height_ - 0.5;
}

Mat3 MountRotation(const Vec3& rpy_deg) {
  // sim owns the mount convention (sim::CameraMount) and writes the MJCF
  // camera from it; using its rotation here keeps the two from drifting.
  // The OpenCV camera in the mount frame (x optical axis, y left, z up):
  // image right = -y, image down = -z, optical axis = +x.
  Mat3 R_mount_cam;
  R_mount_cam.col(0) = -Vec3::UnitY();
  R_mount_cam.col(1) = -Vec3::UnitZ();
  R_mount_cam.col(2) = Vec3::UnitX();
  return sim::CameraMountRotation(rpy_deg) * R_mount_cam;
}

}  // namespace uavtb::render
