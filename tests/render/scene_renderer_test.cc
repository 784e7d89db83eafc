// SceneRenderer: geometry, depth, colour and errors (scene_fixture.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "scene_fixture.h"

namespace uavtb::render::internal {
namespace {

TEST_F(SceneRendererTest, MjcfCameraMatchesZeroMount) {
  // xyaxes="0 -1 0 0 0 1" is the zero mount of sim::CameraMount.
  const double* q = model_->cam_quat + 4 * view_.cam_id;
  const Mat3 R_body_mjcam = Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
  EXPECT_NEAR((R_body_mjcam * Vec3(1, -1, -1).asDiagonal() - MountRotation(Vec3::Zero())).norm(),
              0.0, 1e-9);
}

TEST_F(SceneRendererTest, ImageIsTopDownWithLeftOnTheLeft) {
  // MJCF camera as written: looks along world +x. A ball up and to the left.
  Place("ball", Vec3(4.0, 0.6, 0.5));
  GroundTruth truth;
  RenderRequest request;
  request.segmentation = true;
  ASSERT_TRUE(Render(request, &truth).ok());
  int count = 0;
  const Vec2 c = Centroid(truth.object_id, kBall, &count);
  ASSERT_GT(count, 0);
  EXPECT_LT(c.x(), 319.5 - 20);
  EXPECT_LT(c.y(), 239.5 - 20);
}

struct ProjectionCase {
  Vec3 rpy_deg;  // mount
  double body_yaw_deg;
  Vec3 p_cam;  // ball centre in the camera frame
};

TEST_F(SceneRendererTest, BallAppearsWhereTheCameraModelProjectsIt) {
  const std::vector<ProjectionCase> cases = {
      {Vec3(0, 0, 0), 0, Vec3(0, 0, 4)},
      {Vec3(0, 0, 0), 0, Vec3(0.6, -0.4, 4)},
      {Vec3(0, 20, 0), 30, Vec3(-0.8, 0.5, 5)},
      {Vec3(0, -30, 15), -60, Vec3(0.9, 0.6, 3.5)},
      {Vec3(25, 10, -20), 120, Vec3(-0.5, -0.7, 4.5)},
  };
  for (const ProjectionCase& c : cases) {
    SCOPED_TRACE(::testing::Message()
                 << "rpy " << c.rpy_deg.transpose() << " p_cam " << c.p_cam.transpose());
    SetRig(Vec3(1, -2, 0.5), Quat(Eigen::AngleAxisd(DegToRad(c.body_yaw_deg), Vec3::UnitZ())),
           c.rpy_deg);
    Place("ball", WorldFromCam(c.p_cam));
    GroundTruth truth;
    RenderRequest request;
    request.segmentation = true;
    ASSERT_TRUE(Render(request, &truth).ok());
    int count = 0;
    const Vec2 centroid = Centroid(truth.object_id, kBall, &count);
    const Vec2 uv = *Camera().Project(c.p_cam);
    ASSERT_GT(count, 50);
    EXPECT_LT((centroid - uv).norm(), 0.5)
        << "centroid " << centroid.transpose() << " projected " << uv.transpose();
    // The label's pose is the ball's in the OpenCV camera frame.
    const ObjectLabel* ball = Find(truth, kBall);
    ASSERT_NE(ball, nullptr);
    EXPECT_NEAR((ball->p_cam_obj - c.p_cam).norm(), 0.0, 1e-6);
    EXPECT_TRUE(ball->in_view);
    EXPECT_EQ(ball->visible_px, count);
  }
}

TEST_F(SceneRendererTest, DepthIsDistanceAlongTheOpticalAxis) {
  const Vec3 p_cam_ball(0.3, -0.2, 4.0);
  const double radius = 0.08;
  Place("ball", WorldFromCam(p_cam_ball));
  Place("plate", WorldFromCam(Vec3(-1.0, 0, 6.0)));  // faces the camera (unrotated)
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  ASSERT_EQ(truth.depth_m.type(), CV_32FC1);
  ASSERT_EQ(truth.depth_m.size(), cv::Size(640, 480));

  // Ball: the pixel nearest its projected centre; the ray through that pixel
  // hits the sphere at z = s, |s * ray_z1 - c| = r (smallest root).
  const CameraModel camera = Camera();
  const Vec2 uv = *camera.Project(p_cam_ball);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  const Vec3 ray = camera.Unproject(Vec2(u, v), 1.0);
  const double b = ray.dot(p_cam_ball), a = ray.squaredNorm();
  const double z_true =
      (b - std::sqrt(b * b - a * (p_cam_ball.squaredNorm() - radius * radius))) / a;
  EXPECT_NEAR(truth.depth_m.at<float>(v, u), z_true, 0.01);

  // Plate: its front face is flat at z = 6 - 0.01 in the camera frame.
  const Vec2 uv_plate = *camera.Project(Vec3(-1.0, 0.2, 5.99));
  EXPECT_NEAR(
      truth.depth_m.at<float>(static_cast<int>(uv_plate.y()), static_cast<int>(uv_plate.x())), 5.99,
      0.002);
  // Nothing drawn above the horizon (no skybox geometry): the far plane.
  EXPECT_NEAR(truth.depth_m.at<float>(5, 5), 50.0 * 2.0, 0.5);
}

TEST_F(SceneRendererTest, ColourImageIsBgrWithTheObjectsColours) {
  Place("ball", Vec3(4, 0, 0));
  Place("plate", Vec3(6, -1, 0));
  GroundTruth truth;
  RenderRequest request;
  request.segmentation = true;
  ASSERT_TRUE(Render(request, &truth).ok());
  ASSERT_EQ(bgr_.type(), CV_8UC3);
  ASSERT_EQ(bgr_.size(), cv::Size(640, 480));
  EXPECT_GT(cv::mean(bgr_)[1], 10.0);  // not black: the grey ground fills the lower half
  const cv::Vec3b ball = bgr_.at<cv::Vec3b>(240, 320);
  ASSERT_EQ(truth.object_id.at<uint16_t>(240, 320), kBall);
  EXPECT_GT(ball[2], 60);  // red is the third channel
  EXPECT_LT(ball[0], ball[2] / 3);
  EXPECT_LT(ball[1], ball[2] / 3);
  const Vec2 uv = *Camera().Project(Vec3(1, 0, 6));
  const int u = static_cast<int>(uv.x()), v = static_cast<int>(uv.y());
  ASSERT_EQ(truth.object_id.at<uint16_t>(v, u), kPlate);
  const cv::Vec3b plate = bgr_.at<cv::Vec3b>(v, u);
  EXPECT_GT(plate[0], 60);  // blue is the first channel
  EXPECT_LT(plate[2], plate[0] / 3);
  EXPECT_LT(plate[1], plate[0] / 3);
}

TEST_F(SceneRendererTest, OnlyWhatWasAskedForIsFilled) {
  Place("ball", Vec3(4, 0, 0));
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  RenderRequest request;
  request.labels = false;
  ASSERT_TRUE(Render(request, &truth).ok());
  EXPECT_TRUE(truth.depth_m.empty());
  EXPECT_TRUE(truth.object_id.empty());
  EXPECT_TRUE(truth.labels.empty());
  EXPECT_EQ(timings_.segmentation_ms, 0.0);
  ASSERT_TRUE(Render(Everything(), nullptr).ok());  // no truth: colour only
  EXPECT_FALSE(bgr_.empty());
  EXPECT_EQ(timings_.segmentation_ms, 0.0);
}

TEST_F(SceneRendererTest, CameraLargerThanTheOffscreenBufferIsAnError) {
  view_.width = 1280;
  view_.height = 720;
  const Status status = Render(RenderRequest{}, nullptr);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("off-screen buffer is 640x480"), std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("rig/cam"), std::string::npos);
}

TEST_F(SceneRendererTest, BadInputsAreErrors) {
  view_.cam_id = 7;
  EXPECT_FALSE(Render(RenderRequest{}, nullptr).ok());
  view_.cam_id = 0;
  visible_.pop_back();
  EXPECT_FALSE(Render(RenderRequest{}, nullptr).ok());
  std::vector<sim::ObjectInfo> bad = objects_;
  bad[1].geom_ids.push_back(99);
  EXPECT_FALSE(SceneRenderer::Create(model_.get(), bad).ok());
}
}  // namespace
}  // namespace uavtb::render::internal
