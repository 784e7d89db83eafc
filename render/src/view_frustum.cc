#include "uavtb/render/view_frustum.h"

#include <algorithm>
#include <cmath>

namespace uavtb::render::internal {
namespace {

// Range of image coordinates (one axis) a sphere can cover: the tangent
// planes through the camera centre containing the other image axis touch the
// sphere at angles theta +- alpha from the optical axis, with
// theta = atan2(c_a, c_z) and alpha = asin(r / hypot(c_a, c_z)).
// Returns false when that range is unbounded (tangent at or beyond 90 deg).
bool AxisRange(double c_a, double c_z, double r, double f, double c, double* lo, double* hi) {
  const double d = std::hypot(c_a, c_z);
  if (d <= r) return false;
  const double theta = std::atan2(c_a, c_z);
  const double alpha = std::asin(r / d);
  constexpr double kLimit = 1.5707963267948966 - 1e-6;  // just under 90 deg
  if (theta + alpha >= kLimit || theta - alpha <= -kLimit) return false;
  *lo = c + f * std::tan(theta - alpha);
  *hi = c + f * std::tan(theta + alpha);
  return true;
}

}  // namespace

ViewFrustum::ViewFrustum(const CameraModel& camera, const Vec3& p_world_cam,
                         const Mat3& R_world_cam, double znear_m, double zfar_m)
    : camera_(camera),
      p_world_cam_(p_world_cam),
      R_cam_world_(R_world_cam.transpose()),
      znear_m_(znear_m),
      zfar_m_(zfar_m) {
  // Half-extents of the image plane at z = 1, to the outer pixel edges.
  const double left = (camera.cx() + 0.5) / camera.fx();
  const double right = (camera.width() - 0.5 - camera.cx()) / camera.fx();
  const double top = (camera.cy() + 0.5) / camera.fy();
  const double bottom = (camera.height() - 0.5 - camera.cy()) / camera.fy();
  n_left_ = Vec3(-1, 0, -left).normalized();
  n_right_ = Vec3(1, 0, -right).normalized();
  n_top_ = Vec3(0, -1, -top).normalized();
  n_bottom_ = Vec3(0, 1, -bottom).normalized();
}

bool ViewFrustum::MayShow(const Vec3& centre_world, double radius) const {
  const Vec3 c = ToCamera(centre_world);
  if (c.z() + radius < znear_m_ || c.z() - radius > zfar_m_) return false;
  const auto outside = [&](const Vec3& n) { return n.dot(c) > radius; };
  return !(outside(n_left_) || outside(n_right_) || outside(n_top_) || outside(n_bottom_));
}

cv::Rect ViewFrustum::ImageBounds(const Vec3& centre_world, double radius) const {
  const cv::Rect image(0, 0, camera_.width(), camera_.height());
  if (!MayShow(centre_world, radius)) return cv::Rect();
  const Vec3 c = ToCamera(centre_world);
  double u_lo = -0.5, u_hi = camera_.width() - 0.5, v_lo = -0.5, v_hi = camera_.height() - 0.5;
  // Behind or straddling the camera plane: the projection is unbounded.
  if (c.z() > radius) {
    double lo, hi;
    if (AxisRange(c.x(), c.z(), radius, camera_.fx(), camera_.cx(), &lo, &hi)) {
      u_lo = lo;
      u_hi = hi;
    }
    if (AxisRange(c.y(), c.z(), radius, camera_.fy(), camera_.cy(), &lo, &hi)) {
      v_lo = lo;
      v_hi = hi;
    }
  }
  // Pixel i covers [i - 0.5, i + 0.5); one pixel of margin for rasterisation.
  // Clamping keeps near-90-degree tangents representable as int.
  const double kFar = 1e6;
  u_lo = std::clamp(u_lo, -kFar, kFar);
  u_hi = std::clamp(u_hi, -kFar, kFar);
  v_lo = std::clamp(v_lo, -kFar, kFar);
  v_hi = std::clamp(v_hi, -kFar, kFar);
  const int u0 = static_cast<int>(std::floor(u_lo + 0.5)) - 1;
  const int u1 = static_cast<int>(std::floor(u_hi + 0.5)) + 1;
  const int v0 = static_cast<int>(std::floor(v_lo + 0.5)) - 1;
  const int v1 = static_cast<int>(std::floor(v_hi + 0.5)) + 1;
  return cv::Rect(cv::Point(u0, v0), cv::Point(u1 + 1, v1 + 1)) & image;
}

}  // namespace uavtb::render::internal
