// A camera's view frustum in the world (private to render/): conservative
// culling of bounding spheres, and the image rectangle a sphere can cover.
// Pure geometry, tested without a GL context.
#pragma once

#include <opencv2/core.hpp>

#include "uavtb/core/types.h"
#include "uavtb/render/camera_model.h"

namespace uavtb::render::internal {

class ViewFrustum {
 public:
  // R_world_cam / p_world_cam: OpenCV camera pose in the world; znear/zfar in
  // metres along the optical axis.
  ViewFrustum(const CameraModel& camera, const Vec3& p_world_cam, const Mat3& R_world_cam,
              double znear_m, double zfar_m);

  // False only when the sphere is entirely outside the frustum, so it cannot
  // cover a pixel.
  bool MayShow(const Vec3& centre_world, double radius) const;

  // Image rectangle (row 0 at the top) containing every pixel the sphere can
  // cover, clipped to the image; empty when it covers none. Falls back to the
  // whole image along an axis where the sphere reaches 90 degrees off-axis.
  cv::Rect ImageBounds(const Vec3& centre_world, double radius) const;

 private:
  Vec3 ToCamera(const Vec3& p_world) const { return R_cam_world_ * (p_world - p_world_cam_); }

  CameraModel camera_;
  Vec3 p_world_cam_;
  Mat3 R_cam_world_;
  double znear_m_, zfar_m_;
  // Outward unit normals of the four side planes (through the camera centre).
  Vec3 n_left_, n_right_, n_top_, n_bottom_;
};

}  // namespace uavtb::render::internal
