#include "uavtb/render/view_frustum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/core/frames.h"

namespace uavtb::render::internal {
namespace {

// Camera at the origin with the zero mount on an unrotated body: optical axis
// world +x, image right world -y, image down world -z.
class ViewFrustumTest : public ::testing::Test {
 protected:
  CameraModel camera_ = CameraModel::FromFovy(60.0, 640, 480);
  ViewFrustum frustum_{camera_, Vec3::Zero(), MountRotation(Vec3::Zero()), 0.1, 100.0};
};

TEST_F(ViewFrustumTest, CullsOnlySpheresEntirelyOutside) {
  EXPECT_TRUE(frustum_.MayShow(Vec3(10, 0, 0), 0.1));
  EXPECT_FALSE(frustum_.MayShow(Vec3(-10, 0, 0), 1.0));   // behind
  EXPECT_TRUE(frustum_.MayShow(Vec3(-0.5, 0, 0), 1.0));   // around the camera
  EXPECT_FALSE(frustum_.MayShow(Vec3(200, 0, 0), 10.0));  // beyond zfar
  // The top edge is 30 deg above the axis; a sphere just above it.
  const double half = DegToRad(30.0);
  const Vec3 above = 10.0 * Vec3(std::cos(half + 0.05), 0, std::sin(half + 0.05));
  const double gap = 10.0 * std::sin(0.05);  // distance from the top plane
  EXPECT_FALSE(frustum_.MayShow(above, 0.9 * gap));
  EXPECT_TRUE(frustum_.MayShow(above, 1.1 * gap));
  // Left edge: half-width angle atan(320 / fx).
  const double half_x = std::atan(320.0 / camera_.fx());
  const Vec3 left = 10.0 * Vec3(std::cos(half_x + 0.05), std::sin(half_x + 0.05), 0);
  EXPECT_FALSE(frustum_.MayShow(left, 0.9 * gap));
  EXPECT_TRUE(frustum_.MayShow(left, 1.1 * gap));
}

TEST_F(ViewFrustumTest, ImageBoundsContainTheProjectedSphere) {
  const Mat3 R_world_cam = MountRotation(Vec3::Zero());
  const double r = 0.4;
  for (const Vec3& p_cam : {Vec3(0, 0, 5), Vec3(1.5, -1.0, 4), Vec3(-2.5, 1.2, 3)}) {
    const Vec3 centre = R_world_cam * p_cam;
    const cv::Rect bounds = frustum_.ImageBounds(centre, r);
    ASSERT_FALSE(bounds.empty());
    // Every sampled surface point projects inside; the box is not much wider
    // than the sphere's silhouette (about 2 f r / z).
    for (int i = 0; i < 200; ++i) {
      const double a = 0.1 * i, b = 0.37 * i;
      const Vec3 s =
          p_cam + r * Vec3(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b));
      const Vec2 uv = *camera_.Project(s);
      if (!camera_.InImage(uv)) continue;
      EXPECT_TRUE(bounds.contains(
          cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())))));
    }
    EXPECT_LT(bounds.width, 2.0 * camera_.fx() * r / (p_cam.z() - r) + 4);
  }
}

TEST_F(ViewFrustumTest, ImageBoundsOfSpheresOutsideOrAroundTheCamera) {
  EXPECT_TRUE(frustum_.ImageBounds(Vec3(-10, 0, 0), 1.0).empty());
  EXPECT_EQ(frustum_.ImageBounds(Vec3(0.2, 0, 0), 1.0), cv::Rect(0, 0, 640, 480));
  // Straddling the image border: clipped to the image.
  const cv::Rect clipped = frustum_.ImageBounds(Vec3(5, 4.2, 0), 0.5);
  EXPECT_EQ(clipped.x, 0);
  EXPECT_GT(clipped.width, 0);
}

}  // namespace
}  // namespace uavtb::render::internal
