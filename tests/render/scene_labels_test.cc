// SceneRenderer: ground-truth labels, visibility and hidden objects
// (scene_fixture.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "scene_fixture.h"

namespace uavtb::render::internal {
namespace {

TEST_F(SceneRendererTest, HalfHiddenObjectHasHalfItsPixelsVisible) {
  // The screen covers world y in [0, 1] at x = 3: exactly the left half
  // (world +y) of the plate at x = 6 as seen from the origin.
  Place("plate", Vec3(6, 0, 0));
  Place("screen", Vec3(3, 0.5, 0));
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  const ObjectLabel* plate = Find(truth, kPlate);
  const ObjectLabel* screen = Find(truth, kScreen);
  ASSERT_NE(plate, nullptr);
  ASSERT_NE(screen, nullptr);
  EXPECT_NEAR(plate->visible_fraction, 0.5, 0.05);
  EXPECT_NEAR(screen->visible_fraction, 1.0, 1e-9);
  // Unoccluded, the plate's front face (1 m square at 5.99 m) covers (f/5.99)^2.
  const double side_px = Camera().fy() / 5.99;
  EXPECT_NEAR(plate->unoccluded_px, side_px * side_px, 0.03 * side_px * side_px);
  // Its box is the visible (right) half only.
  EXPECT_NEAR(plate->box.x, 319.5, 1.0);
  EXPECT_NEAR(plate->box.width, side_px / 2, 2.0);
  EXPECT_NEAR(plate->box.height, side_px, 2.0);
  EXPECT_NEAR(plate->range_m, 6.0, 1e-9);
  EXPECT_NEAR(plate->azimuth_rad, 0.0, 1e-9);
  // Screen: left of and nearer than the plate.
  EXPECT_LT(screen->azimuth_rad, 0.0);
  EXPECT_NEAR(screen->elevation_rad, 0.0, 1e-9);

  // The segmentation holds only known labels (no multisample blends).
  std::set<int> seen;
  for (int v = 0; v < truth.object_id.rows; ++v) {
    for (int u = 0; u < truth.object_id.cols; ++u) seen.insert(truth.object_id.at<uint16_t>(v, u));
  }
  EXPECT_EQ(seen, (std::set<int>{0, kPlate, kScreen}));
}

TEST_F(SceneRendererTest, LabelsWithoutSegmentationMatchTheFullImage) {
  // Labels alone draw and read only the labelled objects' rectangle; the
  // numbers must be those of the full segmentation.
  Place("plate", Vec3(6, 0, 0));
  Place("screen", Vec3(3, 0.5, 0));
  Place("ball", Vec3(5, -0.6, 0.3));
  GroundTruth full, labels_only;
  ASSERT_TRUE(Render(Everything(), &full).ok());
  RenderRequest request;  // labels and visibility, no segmentation image
  ASSERT_TRUE(Render(request, &labels_only).ok());
  EXPECT_TRUE(labels_only.object_id.empty());
  ASSERT_EQ(full.labels.size(), labels_only.labels.size());
  for (size_t i = 0; i < full.labels.size(); ++i) {
    const ObjectLabel& a = full.labels[i];
    const ObjectLabel& b = labels_only.labels[i];
    EXPECT_EQ(a.label_id, b.label_id);
    EXPECT_EQ(a.visible_px, b.visible_px) << a.name;
    EXPECT_EQ(a.box, b.box) << a.name;
    EXPECT_EQ(a.unoccluded_px, b.unoccluded_px) << a.name;
  }
  EXPECT_GT(Find(labels_only, kBall)->visible_px, 0);
}

TEST_F(SceneRendererTest, GroundPlaneOccludesWhatIsBelowIt) {
  // Camera tilted down at a plate sunk halfway into the ground (z = -3): the
  // ground hides the lower half in both segmentation paths.
  SetRig(Vec3::Zero(), Quat::Identity(), Vec3(0, -25, 0));
  Place("plate", Vec3(6, 0, -3));
  GroundTruth full, labels_only;
  ASSERT_TRUE(Render(Everything(), &full).ok());
  ASSERT_TRUE(Render(RenderRequest{}, &labels_only).ok());
  const ObjectLabel* a = Find(full, kPlate);
  const ObjectLabel* b = Find(labels_only, kPlate);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_GT(a->visible_fraction, 0.4);
  EXPECT_LT(a->visible_fraction, 0.6);
  EXPECT_EQ(a->visible_px, b->visible_px);
  EXPECT_EQ(a->box, b->box);
}

TEST_F(SceneRendererTest, NoLabelledObjectInViewSkipsTheSegmentationDraw) {
  GroundTruth truth;
  ASSERT_TRUE(Render(RenderRequest{}, &truth).ok());
  EXPECT_EQ(truth.labels.size(), 3u);
  for (const ObjectLabel& label : truth.labels) EXPECT_FALSE(label.in_view);
  EXPECT_EQ(timings_.drawn_geoms, 1);  // the ground
  EXPECT_EQ(timings_.draw_calls, 1);   // the colour pass only
}

TEST_F(SceneRendererTest, HiddenObjectsVanishFromEveryOutput) {
  Place("plate", Vec3(6, 0, 0));
  Place("screen", Vec3(3, 0.5, 0));
  visible_[3] = false;  // the screen
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  const ObjectLabel* plate = Find(truth, kPlate);
  const ObjectLabel* screen = Find(truth, kScreen);
  ASSERT_NE(plate, nullptr);
  ASSERT_NE(screen, nullptr);
  EXPECT_FALSE(screen->in_view);
  EXPECT_EQ(screen->visible_px, 0);
  EXPECT_EQ(screen->unoccluded_px, 0);
  EXPECT_GT(plate->visible_fraction, 0.98);
  EXPECT_EQ(cv::countNonZero(truth.object_id == kScreen), 0);
  // Where the screen was, the plate shows: blue in colour, 5.99 m in depth.
  const int u = 300, v = 240;
  ASSERT_EQ(truth.object_id.at<uint16_t>(v, u), kPlate);
  const cv::Vec3b bgr = bgr_.at<cv::Vec3b>(v, u);
  EXPECT_GT(bgr[0], 60);
  EXPECT_LT(bgr[2], bgr[0] / 3);
  EXPECT_NEAR(truth.depth_m.at<float>(v, u), 5.99, 0.002);
}

TEST_F(SceneRendererTest, LabelsCoverEveryObjectButTheCarrier) {
  Place("ball", Vec3(4, 0, 0));
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  ASSERT_EQ(truth.labels.size(), 3u);
  EXPECT_EQ(Find(truth, kRig), nullptr);
  const ObjectLabel* plate = Find(truth, kPlate);  // parked overhead: out of view
  ASSERT_NE(plate, nullptr);
  EXPECT_FALSE(plate->in_view);
  EXPECT_EQ(plate->unoccluded_px, 0);
  EXPECT_NEAR(plate->elevation_rad, DegToRad(90.0), 1e-9);
  EXPECT_EQ(plate->name, "plate");
  // Only the ball needed an unoccluded pass; the parked objects and the rig's
  // hull (behind the camera) were culled: ground and ball were drawn.
  EXPECT_EQ(timings_.unoccluded_passes, 1);
  EXPECT_EQ(timings_.draw_calls, 3);  // colour, segmentation, the ball alone
  EXPECT_EQ(timings_.drawn_geoms, 2);
  EXPECT_NEAR(Find(truth, kBall)->visible_fraction, 1.0, 1e-9);
}

TEST_F(SceneRendererTest, VisibilityOffSkipsUnoccludedPasses) {
  Place("ball", Vec3(4, 0, 0));
  GroundTruth truth;
  RenderRequest request;
  request.visibility = false;
  ASSERT_TRUE(Render(request, &truth).ok());
  const ObjectLabel* ball = Find(truth, kBall);
  ASSERT_NE(ball, nullptr);
  EXPECT_GT(ball->visible_px, 0);
  EXPECT_EQ(ball->unoccluded_px, 0);
  EXPECT_EQ(timings_.unoccluded_passes, 0);
}

TEST(PoseLabelTest, RelativePoseAndAngles) {
  // Camera at (1, 2, 3) with the zero mount on an unrotated body: looks along
  // world +x, image right = world -y, image down = world -z.
  const Mat3 R_world_cam = MountRotation(Vec3::Zero());
  const Quat q_world_obj(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const ObjectLabel label = PoseLabel(Vec3(1, 2, 3), R_world_cam, Vec3(11, 3, 5), q_world_obj);
  EXPECT_NEAR((label.p_cam_obj - Vec3(-1, -2, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(label.range_m, std::sqrt(105.0), 1e-12);
  EXPECT_NEAR(label.azimuth_rad, std::atan2(-1.0, 10.0), 1e-12);  // left: negative
  EXPECT_NEAR(label.elevation_rad, std::atan2(2.0, std::hypot(1.0, 10.0)), 1e-12);  // up
  const Mat3 R_cam_obj = R_world_cam.transpose() * q_world_obj.toRotationMatrix();
  EXPECT_NEAR((label.q_cam_obj.toRotationMatrix() - R_cam_obj).norm(), 0.0, 1e-12);
}
}  // namespace
}  // namespace uavtb::render::internal
