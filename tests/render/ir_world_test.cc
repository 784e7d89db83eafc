// Infrared mode on a real World (open_field.xml + quadrotor.xml): every
// vehicle's temperatures, motors brighter than the shell, colour unchanged.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "support/world_renderer.h"
#include "uavtb/render/renderer.h"
#include "uavtb/render/scene_renderer.h"
#include "uavtb/render/thermal.h"

namespace uavtb::render {
namespace {

// open_field.xml with a leader 1.5 m ahead of the follower's nose camera, at
// the same height: the camera sees the leader's rear, its motors under the
// rotor discs and its canopy above the hull, against sky above and ground
// below the horizon.
class IrWorldTest : public uavtb::testing::WorldRendererSuite<IrWorldTest> {
 public:
  static sim::WorldSpec Spec() {
    sim::WorldSpec spec = uavtb::testing::OpenFieldSpec();
    spec.vehicles = {uavtb::testing::Quadrotor("leader", Vec3(1.5, 0, 30)),
                     uavtb::testing::Quadrotor("follower", Vec3(0, 0, 30),
                                               {uavtb::testing::Camera("nose", 640, 480)})};
    return spec;
  }

 protected:
  // Pixel where the nose camera sees a point given in the leader's body frame.
  static cv::Point Pixel(const Vec3& p_leader) {
    const mjData* d = world_->data();
    const int body = mj_name2id(world_->model(), mjOBJ_BODY, "leader/base");
    const int cam = world_->CameraId("follower", "nose");
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_world_body(d->xmat +
                                                                                      9 * body);
    const Vec3 p_world = Eigen::Map<const Vec3>(d->xpos + 3 * body) + R_world_body * p_leader;
    const Vec3 p_world_cam = Eigen::Map<const Vec3>(d->cam_xpos + 3 * cam);
    const Mat3 R_world_cam = internal::CameraRotationInWorld(d, cam);
    const std::optional<Vec2> uv = renderer_->Model(*world_, "follower/nose")
                                       ->Project(R_world_cam.transpose() * (p_world - p_world_cam));
    EXPECT_TRUE(uv.has_value());
    return uv ? cv::Point(static_cast<int>(std::lround(uv->x())),
                          static_cast<int>(std::lround(uv->y())))
              : cv::Point(0, 0);
  }

  // Median of the 3 x 3 pixels around p.
  static int Median3x3(const cv::Mat& image, cv::Point p) {
    std::vector<int> values;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) values.push_back(image.at<std::uint8_t>(p.y + dv, p.x + du));
    }
    std::nth_element(values.begin(), values.begin() + 4, values.end());
    return values[4];
  }
};

TEST_F(IrWorldTest, TheComposedModelCarriesEveryVehiclesTemperatures) {
  StatusOr<internal::ThermalTable> table = internal::ThermalTable::FromModel(world_->model());
  ASSERT_TRUE(table.ok()) << table.status().message();
  const IrOptions options;
  auto geom_k = [&](const char* name) {
    const int id = mj_name2id(world_->model(), mjOBJ_GEOM, name);
    EXPECT_GE(id, 0) << name;
    return table->GeomK(id, options);
  };
  for (const std::string vehicle : {"leader", "follower"}) {
    SCOPED_TRACE(vehicle);
    EXPECT_EQ(geom_k((vehicle + "/motor0").c_str()), 335);
    EXPECT_EQ(geom_k((vehicle + "/battery").c_str()), 315);  // ir:geom: over metal
    EXPECT_EQ(geom_k((vehicle + "/canopy").c_str()), 298);
    EXPECT_EQ(geom_k((vehicle + "/rotor2").c_str()), 300);
  }
  EXPECT_EQ(geom_k("ground"), 292);
  EXPECT_EQ(geom_k("building0/roof"), 315);
  EXPECT_EQ(table->SkyK(options), 230);
}

TEST_F(IrWorldTest, MotorsAreBrighterThanTheShellAndTheSkyDarkerThanTheGround) {
  RenderRequest request;
  request.ir = IrOptions{};
  StatusOr<Frame> frame = renderer_->Render(*world_, "follower/nose", request, nullptr);
  ASSERT_TRUE(frame.ok()) << frame.status().message();
  const cv::Mat& image = frame->image;
  ASSERT_EQ(image.type(), CV_8UC1);
  ASSERT_EQ(image.size(), cv::Size(640, 480));

  const double rotor_offset_m = sim::QuadrotorParams{}.arm_m / std::sqrt(2.0);
  const int shell = Median3x3(image, Pixel(Vec3(-0.04, 0, 0.05)));
  for (const double y : {rotor_offset_m, -rotor_offset_m}) {  // the rear motors, 1 and 2
    const int motor = Median3x3(image, Pixel(Vec3(-rotor_offset_m, y, 0.025)));
    EXPECT_GT(motor, shell + 10) << "motor at y " << y;
  }
  const int sky = Median3x3(image, cv::Point(320, 5));
  const int ground = Median3x3(image, cv::Point(320, 474));
  EXPECT_LT(sky + 50, ground);
  EXPECT_LT(ground, 255);
}

TEST_F(IrWorldTest, ColourAndLabelsAreUnchangedByIr) {
  RenderRequest colour;
  colour.depth = colour.segmentation = true;
  GroundTruth before, ir_truth, after;
  StatusOr<Frame> first = renderer_->Render(*world_, "follower/nose", colour, &before);
  RenderRequest infrared = colour;
  infrared.ir = IrOptions{};
  StatusOr<Frame> ir = renderer_->Render(*world_, "follower/nose", infrared, &ir_truth);
  StatusOr<Frame> second = renderer_->Render(*world_, "follower/nose", colour, &after);
  ASSERT_TRUE(first.ok() && ir.ok() && second.ok());
  EXPECT_EQ(cv::norm(first->image, second->image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(before.object_id, ir_truth.object_id, cv::NORM_INF), 0.0);
  ASSERT_EQ(before.labels.size(), 1u);
  ASSERT_EQ(ir_truth.labels.size(), 1u);
  EXPECT_EQ(before.labels[0].visible_px, ir_truth.labels[0].visible_px);
  EXPECT_EQ(before.labels[0].box, ir_truth.labels[0].box);
  // Depth: the same up to the skybox, which the infrared pass does not draw
  // (IrSceneTest.DepthAndSegmentationAreTheColourOnes).
  const double far_m = world_->model()->vis.map.zfar * world_->model()->stat.extent;
  const cv::Mat inside_skybox = before.depth_m < 0.4 * far_m;
  cv::Mat diff;
  cv::absdiff(before.depth_m, ir_truth.depth_m, diff);
  EXPECT_EQ(cv::norm(diff, cv::NORM_INF, inside_skybox), 0.0);
}

}  // namespace
}  // namespace uavtb::render
