// A vehicle skinned as a catalogue airframe, seen by a vehicle camera (through
// Renderer) and by a world camera ("world/<name>"), on open_field.xml: segmentation
// finds the airframe under the vehicle's label id, at the airframe's size.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "support/world_renderer.h"
#include "uavtb/render/renderer.h"
#include "uavtb/sim/airframes.h"

namespace uavtb::render {
namespace {

class AirframeRenderTest : public uavtb::testing::WorldRendererSuite<AirframeRenderTest> {
 public:
  // A 1.5 m Cessna-like leader 20 m below the follower's belly camera (its
  // wings are thinner than a pixel edge-on), and a tower camera 20 m to its
  // right looking at it, larger than the belly camera (so the off-screen
  // buffer must have been sized for it).
  static sim::WorldSpec Spec() {
    sim::WorldSpec spec = uavtb::testing::OpenFieldSpec();
    sim::VehicleSpec leader = uavtb::testing::Quadrotor("leader", Vec3(20, 0, 30));
    leader.airframe = sim::AirframeSkin{"cessna_like", 1.5};
    sim::CameraMount belly = uavtb::testing::Camera("belly", 320, 240);
    belly.pos_body = Vec3(0, 0, -0.25);  // below the skids
    belly.rpy_deg = Vec3(0, -90, 0);     // straight down, image up = body +x
    spec.vehicles = {leader, uavtb::testing::Quadrotor("follower", Vec3(20, 0, 50.25), {belly})};
    spec.world_cameras = {{"tower", Vec3(20, -20, 30), Vec3(0, 0, 90), 40.0, 480, 360}};
    return spec;
  }

 protected:
  static const ObjectLabel* Find(const GroundTruth& truth, const std::string& name) {
    for (const ObjectLabel& label : truth.labels) {
      if (label.name == name) return &label;
    }
    return nullptr;
  }
};

TEST_F(AirframeRenderTest, SkinnedLeaderIsSegmentedWithItsLabelIdAndSize) {
  RenderRequest request;
  request.segmentation = true;
  GroundTruth truth;
  StatusOr<Frame> frame = renderer_->Render(*world_, "follower/belly", request, &truth);
  ASSERT_TRUE(frame.ok()) << frame.status().message();
  const ObjectLabel* leader = Find(truth, "leader");
  ASSERT_NE(leader, nullptr);
  EXPECT_EQ(leader->label_id, world_->objects()[0].label_id);
  EXPECT_TRUE(leader->in_view);
  EXPECT_GT(leader->visible_px, 20);
  EXPECT_EQ(cv::countNonZero(truth.object_id == leader->label_id), leader->visible_px);
  // The planform from 20 m, f = 120 / tan(30 deg): the 1.5 m span across the
  // image, the length (nose up the image) in the class's proportion. The
  // template's quadrotor (0.57 m square) would be about 6 px either way.
  const double f_px = 120.0 / std::tan(M_PI / 6);
  const Vec3 extent = sim::AirframeExtent(sim::FindAirframe("cessna_like")->params);
  EXPECT_NEAR(leader->box.width, 1.5 * f_px / 20.0, 2.0);
  EXPECT_NEAR(leader->box.height, 1.5 * extent.x() / extent.y() * f_px / 20.0, 2.0);
  EXPECT_NEAR(leader->range_m, 20.0, 0.05);
}

TEST_F(AirframeRenderTest, WorldCameraRendersTheLeaderSideOn) {
  ASSERT_GE(world_->CameraId("world", "tower"), 0);
  RenderRequest request;
  request.segmentation = true;
  GroundTruth truth;
  StatusOr<Frame> frame = renderer_->Render(*world_, "world/tower", request, &truth);
  ASSERT_TRUE(frame.ok()) << frame.status().message();
  const cv::Mat& image = frame->image;
  // A world camera has no carrier: both vehicles are labelled.
  EXPECT_EQ(truth.labels.size(), 2u);
  EXPECT_EQ(image.size(), cv::Size(480, 360));
  const ObjectLabel* leader = Find(truth, "leader");
  ASSERT_NE(leader, nullptr);
  ASSERT_TRUE(leader->in_view);
  EXPECT_GT(leader->visible_px, 50);
  // Straight ahead of the tower, 20 m away; side-on its 1.13 m length shows.
  const cv::Point centre(leader->box.x + leader->box.width / 2,
                         leader->box.y + leader->box.height / 2);
  EXPECT_NEAR(centre.x, 239.5, 4);
  EXPECT_NEAR(centre.y, 179.5, 4);
  EXPECT_NEAR(leader->range_m, 20.0, 0.05);
  const Vec3 extent = sim::AirframeExtent(sim::FindAirframe("cessna_like")->params);
  const double length_px =
      1.5 * extent.x() / extent.maxCoeff() * (180.0 / std::tan(M_PI / 9)) / 20.0;
  EXPECT_NEAR(leader->box.width, length_px, 3.0);
}

}  // namespace
}  // namespace uavtb::render
