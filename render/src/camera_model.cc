#include "uavtb/render/camera_model.h"

#include <cmath>

#include "uavtb/core/frames.h"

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
  // Zero rpy: the OpenCV camera looks along body +x with image right along
  // body -y and image down along body -z (columns are the camera axes in body).
  Mat3 R_body_cam0;
  R_body_cam0.col(0) = -Vec3::UnitY();
  R_body_cam0.col(1) = -Vec3::UnitZ();
  R_body_cam0.col(2) = Vec3::UnitX();
  // Then rotations about the fixed body axes: roll about x (the optical axis
  // of the zero mount), pitch about y, yaw about z. Body y points left, so a
  // positive rotation about it lowers the nose; the mount's "pitch positive =
  // up" is therefore a rotation by -pitch (see tests/core PitchUpRaisesNose).
  const Mat3 R_body_mount = (Eigen::AngleAxisd(DegToRad(rpy_deg.z()), Vec3::UnitZ()) *
                             Eigen::AngleAxisd(-DegToRad(rpy_deg.y()), Vec3::UnitY()) *
                             Eigen::AngleAxisd(DegToRad(rpy_deg.x()), Vec3::UnitX()))
                                .toRotationMatrix();
  return R_body_mount * R_body_cam0;
}

}  // namespace uavtb::render
