// Infrared mode on a tiny lit, shadowed and textured scene: the temperature
// table from MJCF numerics, uniform boxes in temperature order, depth and
// segmentation, colour renders, linear AGC and bad options.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "support/mujoco.h"
#include "uavtb/render/renderer.h"
#include "uavtb/render/scene_renderer.h"
#include "uavtb/render/thermal.h"

namespace uavtb::render::internal {
namespace {

// Three boxes 6 m ahead of the camera over an infinite, reflective, textured
// ground, under a shadow-casting sun, a spot light and the headlight, with a
// skybox and haze: every effect the IR pass must switch off. box_paint and
// box_hot share a textured material; box_hot overrides it per geom; box_bare
// has no material.
constexpr char kBoxesXml[] = R"(
<mujoco model="ir_boxes">
  <statistic extent="2" center="0 0 0"/>
  <visual>
    <global offwidth="400" offheight="300"/>
    <quality offsamples="4"/>
    <map znear="0.01" zfar="50"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.3 0.5 0.9" rgb2="1 1 1"
             width="64" height="384"/>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.1 0.1 0.1" rgb2="0.9 0.9 0.9"
             width="64" height="64"/>
    <material name="paint" texture="checker" texrepeat="4 4" specular="0.9" shininess="0.9"/>
    <material name="floor" texture="checker" texrepeat="2 2" reflectance="0.3"/>
  </asset>
  <custom>
    <numeric name="ir:sky" data="250"/>
    <numeric name="ir:floor" data="290"/>
    <numeric name="ir:paint" data="300"/>
    <numeric name="ir:geom:box_hot" data="340"/>
    <numeric name="not_ir" data="1 2 3"/>
  </custom>
  <worldbody>
    <light directional="true" pos="0 0 10" dir="0.3 0.2 -1" castshadow="true"/>
    <light pos="4 2 2" dir="0.5 -0.5 -1" cutoff="40" castshadow="true" diffuse="1 0.5 0.5"/>
    <geom name="ground" type="plane" size="0 0 1" pos="0 0 -1.5" material="floor"/>
    <body name="rig">
      <camera name="rig/cam" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="paint" pos="6 1.5 -0.5" euler="0 0 30">
      <geom name="box_paint" type="box" size="0.5 0.5 0.5" material="paint"/>
    </body>
    <body name="bare" pos="6 0 -0.5" euler="10 20 0">
      <geom name="box_bare" type="box" size="0.5 0.5 0.5" rgba="0.2 0.8 0.3 1"/>
    </body>
    <body name="hot" pos="6 -1.5 -0.5">
      <geom name="box_hot" type="box" size="0.5 0.5 0.5" material="paint"/>
    </body>
  </worldbody>
</mujoco>
)";

constexpr int kWidth = 400, kHeight = 300;
constexpr int kPaint = 1, kBare = 2, kHot = 3;  // label ids

class IrSceneTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    std::string error;
    model_ = testing::LoadModelFromString(kBoxesXml, &error);
    ASSERT_TRUE(model_) << error;
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    objects_ = {Object("paint", kPaint), Object("bare", kBare), Object("hot", kHot)};
    StatusOr<std::unique_ptr<SceneRenderer>> renderer =
        SceneRenderer::Create(model_.get(), objects_);
    ASSERT_TRUE(renderer.ok()) << renderer.status().message();
    renderer_ = std::move(renderer).value();
    visible_.assign(objects_.size(), true);
    view_.cam_id = mj_name2id(model_.get(), mjOBJ_CAMERA, "rig/cam");
    view_.width = kWidth;
    view_.height = kHeight;
    ASSERT_GE(view_.cam_id, 0);
  }

  sim::ObjectInfo Object(const char* body, int label_id) const {
    sim::ObjectInfo info;
    info.label_id = label_id;
    info.name = body;
    info.kind = "actor";
    info.body_id = mj_name2id(model_.get(), mjOBJ_BODY, body);
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->geom_bodyid[g] == info.body_id) info.geom_ids.push_back(g);
    }
    return info;
  }

  Status Render(const RenderRequest& request, cv::Mat* image, GroundTruth* truth) {
    return renderer_->Render(data_.get(), view_, visible_, request, image, truth, &timings_);
  }

  static RenderRequest Fixed(double range_min_k, double range_max_k) {
    RenderRequest request;
    request.depth = request.segmentation = true;
    IrOptions ir;
    ir.agc = IrOptions::Agc::kFixed;
    ir.range_min_k = range_min_k;
    ir.range_max_k = range_max_k;
    request.ir = ir;
    return request;
  }

  // Pixels of `label` in object_id, shrunk by 3 px: no anti-aliased edge.
  static cv::Mat Interior(const cv::Mat& object_id, int label) {
    cv::Mat mask = object_id == label, interior;
    cv::erode(mask, interior, cv::Mat::ones(7, 7, CV_8U));
    return interior;
  }

  testing::ModelPtr model_;
  testing::DataPtr data_;
  std::vector<sim::ObjectInfo> objects_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::vector<bool> visible_;
  CameraView view_;
  RenderTimings timings_;
};

// Expected grey of agc fixed at gain 1.
double FixedGrey(double t_k, double range_min_k, double range_max_k) {
  return 255.0 * (t_k - range_min_k) / (range_max_k - range_min_k);
}

TEST_F(IrSceneTest, TableResolvesMaterialsOverridesDefaultsAndSky) {
  StatusOr<ThermalTable> table = ThermalTable::FromModel(model_.get());
  ASSERT_TRUE(table.ok()) << table.status().message();
  IrOptions options;
  options.default_temperature_k = 280;
  options.sky_temperature_k = 200;
  auto geom_k = [&](const char* name) {
    return table->GeomK(mj_name2id(model_.get(), mjOBJ_GEOM, name), options);
  };
  EXPECT_EQ(geom_k("ground"), 290);           // ir:floor
  EXPECT_EQ(geom_k("box_paint"), 300);        // ir:paint
  EXPECT_EQ(geom_k("box_hot"), 340);          // ir:geom:box_hot over ir:paint
  EXPECT_EQ(geom_k("box_bare"), 280);         // no material: the default
  EXPECT_EQ(table->GeomK(-1, options), 280);  // not a model geom
  EXPECT_EQ(table->SkyK(options), 250);       // ir:sky over the option
  EXPECT_EQ(table->HottestK(options), 340);
  options.default_temperature_k = 400;
  EXPECT_EQ(table->HottestK(options), 400);
}

TEST_F(IrSceneTest, TableWithoutNumericsUsesTheOptions) {
  std::string error;
  testing::ModelPtr bare = testing::LoadModelFromString(
      R"(<mujoco><worldbody><geom name="g" type="sphere" size="1"/></worldbody></mujoco>)", &error);
  ASSERT_TRUE(bare) << error;
  StatusOr<ThermalTable> table = ThermalTable::FromModel(bare.get());
  ASSERT_TRUE(table.ok()) << table.status().message();
  const IrOptions options;
  EXPECT_EQ(table->GeomK(0, options), options.default_temperature_k);
  EXPECT_EQ(table->SkyK(options), options.sky_temperature_k);
  EXPECT_EQ(table->HottestK(options), options.default_temperature_k);
}

TEST_F(IrSceneTest, BadNumericsAreErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"(<numeric name="ir:nothing" data="300"/>)", "no material 'nothing'"},
      {R"(<numeric name="ir:geom:nothing" data="300"/>)", "no geom 'nothing'"},
      {R"(<numeric name="ir:paint" data="300 310"/>)", "got 2 values"},
      {R"(<numeric name="ir:paint" data="-3"/>)", "got -3"},
      {R"(<numeric name="ir:sky" data="0"/>)", "got 0"},
  };
  for (const auto& [numeric, message] : cases) {
    SCOPED_TRACE(numeric);
    const std::string xml = R"(<mujoco><asset><material name="paint"/></asset><custom>)" + numeric +
                            R"(</custom><worldbody>
        <geom name="g" type="sphere" size="1" material="paint"/></worldbody></mujoco>)";
    std::string error;
    testing::ModelPtr m = testing::LoadModelFromString(xml, &error);
    ASSERT_TRUE(m) << error;
    StatusOr<ThermalTable> table = ThermalTable::FromModel(m.get());
    ASSERT_FALSE(table.ok());
    EXPECT_NE(table.status().message().find(message), std::string::npos)
        << table.status().message();
    EXPECT_FALSE(SceneRenderer::Create(m.get(), {}).ok());
  }
}

TEST_F(IrSceneTest, BoxesAreUniformAndOrderedWhateverTheLighting) {
  // The colour render shows what the IR pass must ignore: the textured,
  // specular box varies a lot.
  cv::Mat bgr;
  GroundTruth truth;
  RenderRequest colour;
  colour.segmentation = true;
  ASSERT_TRUE(Render(colour, &bgr, &truth).ok());
  double lo = 0, hi = 0;
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::minMaxLoc(grey, &lo, &hi, nullptr, nullptr, Interior(truth.object_id, kPaint));
  EXPECT_GT(hi - lo, 40);

  const double range_min_k = 240, range_max_k = 360;
  cv::Mat ir;
  ASSERT_TRUE(Render(Fixed(range_min_k, range_max_k), &ir, &truth).ok());
  ASSERT_EQ(ir.type(), CV_8UC1);
  ASSERT_EQ(ir.size(), cv::Size(kWidth, kHeight));
  ASSERT_EQ(truth.depth_m.size(), ir.size());

  // Geoms (boxes, and the ground: label 0 but nearer than the far plane) and
  // the sky (nothing drawn: depth at the far plane).
  const float far_m = 50.0f * 2.0f;
  const cv::Mat sky = truth.depth_m > 0.999f * far_m;
  cv::Mat ground_mask = (truth.object_id == 0) & ~sky, ground, sky_interior;
  cv::erode(ground_mask, ground, cv::Mat::ones(7, 7, CV_8U));
  cv::erode(sky, sky_interior, cv::Mat::ones(7, 7, CV_8U));
  struct Region {
    const char* name;
    cv::Mat mask;
    double t_k;
  };
  const std::vector<Region> regions = {
      {"sky", sky_interior, 250},
      {"box_bare (default)", Interior(truth.object_id, kBare), 288.15},
      {"ground", ground, 290},
      {"box_paint", Interior(truth.object_id, kPaint), 300},
      {"box_hot", Interior(truth.object_id, kHot), 340}};
  double previous = -1;
  for (const Region& region : regions) {
    SCOPED_TRACE(region.name);
    ASSERT_GT(cv::countNonZero(region.mask), 100);
    cv::minMaxLoc(ir, &lo, &hi, nullptr, nullptr, region.mask);
    EXPECT_LE(hi - lo, 1.0);  // uniform
    const double expected = FixedGrey(region.t_k, range_min_k, range_max_k);
    EXPECT_NEAR(lo, expected, 1.0);
    EXPECT_NEAR(hi, expected, 1.0);
    EXPECT_GT(lo, previous);  // ordered as the temperatures
    previous = hi;
  }
}

TEST_F(IrSceneTest, DepthAndSegmentationAreTheColourOnes) {
  cv::Mat bgr, ir;
  GroundTruth colour_truth, ir_truth;
  RenderRequest colour;
  colour.depth = colour.segmentation = colour.labels = true;
  ASSERT_TRUE(Render(colour, &bgr, &colour_truth).ok());
  RenderRequest infrared = colour;
  infrared.ir = IrOptions{};
  ASSERT_TRUE(Render(infrared, &ir, &ir_truth).ok());
  EXPECT_EQ(cv::norm(colour_truth.object_id, ir_truth.object_id, cv::NORM_INF), 0.0);
  // The same geometry, the same depth, up to the skybox and haze: the colour
  // pass draws the skybox as a cylinder of radius 0.7 zfar around the camera
  // and the haze as a band at the horizon, both covering what lies beyond;
  // the infrared pass draws neither, so its depth reads the geoms out to the
  // far plane, and the far plane where there are none.
  const float far_m = 50.0f * 2.0f;
  const cv::Mat inside_skybox = colour_truth.depth_m < 0.3f * far_m;
  cv::Mat diff;
  cv::absdiff(colour_truth.depth_m, ir_truth.depth_m, diff);
  EXPECT_EQ(cv::norm(diff, cv::NORM_INF, inside_skybox), 0.0);
  EXPECT_GT(cv::countNonZero(inside_skybox), kWidth * kHeight / 3);
  EXPECT_NEAR(ir_truth.depth_m.at<float>(5, 5), far_m, 0.05);
  ASSERT_EQ(colour_truth.labels.size(), ir_truth.labels.size());
  for (size_t i = 0; i < colour_truth.labels.size(); ++i) {
    EXPECT_EQ(colour_truth.labels[i].visible_px, ir_truth.labels[i].visible_px);
    EXPECT_EQ(colour_truth.labels[i].box, ir_truth.labels[i].box);
    EXPECT_EQ(colour_truth.labels[i].unoccluded_px, ir_truth.labels[i].unoccluded_px);
  }
}

TEST_F(IrSceneTest, ColourRendersAreUnchangedByAnIrRender) {
  RenderRequest colour;
  colour.depth = true;
  cv::Mat before, after, ir;
  GroundTruth truth_before, truth_after;
  ASSERT_TRUE(Render(colour, &before, &truth_before).ok());
  ASSERT_TRUE(Render(Fixed(240, 360), &ir, nullptr).ok());
  ASSERT_TRUE(Render(colour, &after, &truth_after).ok());
  ASSERT_EQ(before.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(before, after, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(truth_before.depth_m, truth_after.depth_m, cv::NORM_INF), 0.0);
}

TEST_F(IrSceneTest, LinearAgcStretchesTheFrameToFullRange) {
  RenderRequest request;
  request.segmentation = true;
  request.labels = false;
  IrOptions ir;
  ir.agc_low_percent = 0;
  ir.agc_high_percent = 100;
  request.ir = ir;
  cv::Mat image;
  GroundTruth truth;
  ASSERT_TRUE(Render(request, &image, &truth).ok());
  double lo = 0, hi = 0;
  cv::minMaxLoc(image, &lo, &hi);
  EXPECT_EQ(lo, 0);    // the sky, coldest
  EXPECT_EQ(hi, 255);  // box_hot
  cv::minMaxLoc(image, &lo, &hi, nullptr, nullptr, Interior(truth.object_id, kHot));
  EXPECT_EQ(lo, 255);
  EXPECT_EQ(timings_.draw_calls, 2);  // the IR pass and the segmentation pass
  EXPECT_GT(timings_.ir_ms, 0.0);
}

TEST_F(IrSceneTest, BadOptionsAreRenderErrors) {
  RenderRequest request = Fixed(300, 300);
  cv::Mat image;
  const Status status = Render(request, &image, nullptr);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message(), "render: ir: range_max_k must be > range_min_k (300), got 300");
}

}  // namespace
}  // namespace uavtb::render::internal
