// Renderer on a real sim::World: open_field.xml with a leader 20 m ahead of a
// follower whose nose camera looks at it.
#include "uavtb/render/renderer.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <string>

#include "support/world_renderer.h"

namespace uavtb::render {
namespace {

class RendererTest : public uavtb::testing::WorldRendererSuite<RendererTest> {
 public:
  static sim::WorldSpec Spec() {
    sim::WorldSpec spec = uavtb::testing::OpenFieldSpec();
    spec.vehicles = {uavtb::testing::Quadrotor("leader", Vec3(20, 0, 30)),
                     uavtb::testing::Quadrotor("follower", Vec3(0, 0, 30),
                                               {uavtb::testing::Camera("nose", 320, 240)})};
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

TEST_F(RendererTest, LeaderIsLabelledAheadOfTheFollower) {
  RenderRequest request;
  request.depth = request.segmentation = true;
  GroundTruth truth;
  StatusOr<Frame> frame = renderer_->Render(*world_, "follower/nose", request, &truth);
  ASSERT_TRUE(frame.ok()) << frame.status().message();
  EXPECT_EQ(frame->camera, "follower/nose");
  EXPECT_EQ(frame->stamp, world_->time());
  EXPECT_EQ(frame->image.size(), cv::Size(320, 240));
  EXPECT_EQ(truth.depth_m.size(), cv::Size(320, 240));

  ASSERT_EQ(truth.labels.size(), 1u);  // the carrier gets no label
  const ObjectLabel* leader = Find(truth, "leader");
  ASSERT_NE(leader, nullptr);
  EXPECT_TRUE(leader->in_view);
  // Straight ahead: the nose camera sits 0.15 m ahead of the follower's origin.
  EXPECT_NEAR(leader->range_m, 19.85, 0.05);
  EXPECT_NEAR(leader->p_cam_obj.z(), 19.85, 0.05);
  EXPECT_NEAR(leader->azimuth_rad, 0.0, 0.01);
  const cv::Point centre(leader->box.x + leader->box.width / 2,
                         leader->box.y + leader->box.height / 2);
  EXPECT_NEAR(centre.x, 159.5, 3);
  EXPECT_NEAR(centre.y, 119.5, 3);
  EXPECT_GT(leader->visible_fraction, 0.95);
  EXPECT_EQ(cv::countNonZero(truth.object_id == leader->label_id), leader->visible_px);
}

// Depth is metres along the optical axis: on the leader its front face, on
// the ground below the level camera h fy / (v - cy) for a 30 m high camera.
TEST_F(RendererTest, DepthMatchesTheGeometry) {
  RenderRequest request;
  request.depth = request.segmentation = true;
  GroundTruth truth;
  StatusOr<Frame> frame = renderer_->Render(*world_, "follower/nose", request, &truth);
  ASSERT_TRUE(frame.ok()) << frame.status().message();
  const ObjectLabel* leader = Find(truth, "leader");
  ASSERT_NE(leader, nullptr);
  const cv::Mat on_leader = truth.object_id == leader->label_id;
  double lo = 0, hi = 0;
  cv::minMaxLoc(truth.depth_m, &lo, &hi, nullptr, nullptr, on_leader);
  EXPECT_GT(lo, leader->p_cam_obj.z() - 0.4);
  EXPECT_LT(hi, leader->p_cam_obj.z() + 0.4);
  const CameraModel& cam = frame->camera_model;
  for (int v : {200, 220, 239}) {
    const double expected = 30.0 * cam.fy() / (v - cam.cy());
    EXPECT_NEAR(truth.depth_m.at<float>(v, 40), expected, 0.01 * expected) << v;
  }
}

TEST_F(RendererTest, CameraModelMatchesTheMount) {
  StatusOr<CameraModel> model = renderer_->Model(*world_, "follower/nose");
  ASSERT_TRUE(model.ok()) << model.status().message();
  EXPECT_EQ(model->width(), 320);
  EXPECT_NEAR(model->fovy_deg(), 60.0, 1e-6);
  EXPECT_EQ(model->p_body_cam(), Vec3(0.15, 0, 0));
  // The MJCF camera's orientation (what is rendered) is the model's mount.
  const int cam = world_->CameraId("follower", "nose");
  ASSERT_GE(cam, 0);
  const mjtNum* q = world_->model()->cam_quat + 4 * cam;
  const Mat3 R_body_cvcam =
      Quat(q[0], q[1], q[2], q[3]).toRotationMatrix() * Vec3(1, -1, -1).asDiagonal();
  EXPECT_NEAR((R_body_cvcam - model->R_body_cam()).norm(), 0.0, 1e-6);
}

TEST_F(RendererTest, HiddenLeaderVanishes) {
  RenderRequest request;
  request.segmentation = true;
  GroundTruth truth;
  const int leader_id = world_->objects()[0].label_id;
  world_->SetVisible(leader_id, false);
  StatusOr<Frame> hidden = renderer_->Render(*world_, "follower/nose", request, &truth);
  world_->SetVisible(leader_id, true);
  ASSERT_TRUE(hidden.ok());
  EXPECT_EQ(cv::countNonZero(truth.object_id == leader_id), 0);
  ASSERT_NE(Find(truth, "leader"), nullptr);
  EXPECT_FALSE(Find(truth, "leader")->in_view);
  StatusOr<Frame> shown = renderer_->Render(*world_, "follower/nose", request, &truth);
  ASSERT_TRUE(shown.ok());
  // The leader's pixels differ between the two images.
  const cv::Mat leader_mask = truth.object_id == leader_id;
  ASSERT_GT(cv::countNonZero(leader_mask), 0);
  cv::Mat diff;
  cv::absdiff(hidden->image, shown->image, diff);
  EXPECT_GT(cv::mean(diff, leader_mask)[0] + cv::mean(diff, leader_mask)[2], 20.0);
}

TEST_F(RendererTest, UnknownCamerasAreErrors) {
  GroundTruth truth;
  EXPECT_FALSE(renderer_->Render(*world_, "follower", RenderRequest{}, &truth).ok());
  EXPECT_FALSE(renderer_->Render(*world_, "nobody/nose", RenderRequest{}, &truth).ok());
  EXPECT_FALSE(renderer_->Render(*world_, "leader/nose", RenderRequest{}, &truth).ok());
  EXPECT_FALSE(renderer_->Model(*world_, "follower/tail").ok());
}

}  // namespace
}  // namespace uavtb::render
