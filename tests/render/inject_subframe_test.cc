// Sub-frame injectors on a real World: a bright box crossing the camera's view
// against a black sky, the camera on a vehicle held still in zero gravity.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "uavtb/core/rng.h"
#include "uavtb/render/inject/subframe_blur.h"
#include "uavtb/render/inject/subframes.h"
#include "uavtb/render/renderer.h"

namespace uavtb::render {
namespace {

constexpr char kSpace[] = R"(<mujoco model="space">
  <option timestep="0.002" gravity="0 0 0"/>
  <visual><headlight ambient="0.6 0.6 0.6" diffuse="0.4 0.4 0.4"/></visual>
  <worldbody/>
</mujoco>
)";

constexpr double kSpeed = 20.0;     // m/s, the box's speed along world -y (image right)
constexpr double kDistance = 10.0;  // m ahead of the camera
constexpr int kWidth = 320, kHeight = 240;

RenderRequest ImageOnly() {
  RenderRequest r;
  r.labels = false;
  return r;
}

class SubframeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    warnings_before_ = sim::MujocoWarningCount();
    dir_ = std::filesystem::temp_directory_path() /
           ("uavtb_subframe_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "space.xml") << kSpace;
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    EXPECT_EQ(sim::MujocoWarningCount(), warnings_before_);
  }

  // A vehicle "cam" at the origin looking along +x, and a 1 m box "target"
  // kDistance ahead moving along -y at speed (0: still).
  void Build(double speed) {
    sim::WorldSpec spec;
    spec.world_file = dir_ / "space.xml";
    spec.vehicle_template = std::string(UAVTB_SOURCE_DIR) + "/worlds/quadrotor.xml";
    sim::VehicleSpec cam;
    cam.name = "cam";
    cam.start_pos = Vec3::Zero();
    sim::CameraMount nose;
    nose.name = "nose";
    nose.pos_body = Vec3(0.15, 0, 0);
    nose.width = kWidth;
    nose.height = kHeight;
    cam.cameras = {nose};
    spec.vehicles = {cam};
    sim::ActorSpec target;
    target.name = "target";
    target.size = Vec3(0.5, 0.5, 0.5);
    target.rgb = Vec3(1, 1, 1);
    target.times_s = {0, 10};
    target.positions = {Vec3(kDistance, 1.5, 0), Vec3(kDistance, 1.5 - 10 * speed, 0)};
    spec.actors = {target};
    auto world = sim::World::Create(spec);
    ASSERT_TRUE(world.ok()) << world.status().message();
    world_ = std::move(world).value();
    auto renderer = Renderer::Create(*world_);
    ASSERT_TRUE(renderer.ok()) << renderer.status().message();
    renderer_ = std::move(renderer).value();
    // Motors off and at rest: the camera stays where it is.
    world_->SetMotorCommands(0, {0, 0, 0, 0});
    mjData* d = world_->data();
    for (int i = 0; i < world_->model()->na; ++i) d->act[i] = 0;
    for (int i = 0; i < world_->model()->nv; ++i) d->qvel[i] = 0;
    for (int i = 0; i < 10; ++i) world_->Step();
    source_ = std::make_unique<WorldSubframeSource>(*world_, *renderer_, "cam/nose", ImageOnly());
  }

  Frame RenderNow() {
    auto frame = renderer_->Render(*world_, "cam/nose", ImageOnly(), nullptr);
    EXPECT_TRUE(frame.ok()) << frame.status().message();
    return frame.ok() ? frame.value() : Frame{};
  }

  // Applies `injector` with the world's sub-frame source.
  std::vector<InjectionRecord> Apply(Injector& injector, Frame& frame) {
    Rng rng(1, "inject." + injector.name(), "cam/nose");
    std::vector<InjectionRecord> records;
    Status status;
    InjectContext ctx{rng, nullptr, &records, source_.get(), &status};
    injector.Apply(frame, ctx);
    EXPECT_TRUE(status.ok()) << status.message();
    return records;
  }

  // Image column of the target's centre at time t_s.
  double TargetColumn(const CameraModel& model, double t_s) const {
    const Vec3 p_world(kDistance, 1.5 - speed_ * t_s, 0);
    // Camera at (0.15, 0, 0) looking along +x: x_cam = -y_world, y_cam = -z, z_cam = x - 0.15.
    const Vec3 p_cam(-p_world.y(), -p_world.z(), p_world.x() - 0.15);
    return model.Project(p_cam)->x();
  }

  std::filesystem::path dir_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<WorldSubframeSource> source_;
  double speed_ = 0;
  int warnings_before_ = 0;
};

// First and last column of `row` brighter than `level`; {-1, -1} if none.
std::pair<int, int> LitSpan(const cv::Mat& bgr, int row, int level) {
  int first = -1, last = -1;
  for (int c = 0; c < bgr.cols; ++c) {
    if (bgr.at<cv::Vec3b>(row, c)[1] > level) {
      if (first < 0) first = c;
      last = c;
    }
  }
  return {first, last};
}

TEST_F(SubframeTest, ExposureStreakMatchesTheTargetsImageMotion) {
  speed_ = kSpeed;
  Build(speed_);
  ASSERT_TRUE(world_);
  const Frame sharp = RenderNow();
  const int row = kHeight / 2;
  const auto [s0, s1] = LitSpan(sharp.image, row, 20);
  ASSERT_GE(s0, 0);
  const int sharp_width = s1 - s0 + 1;

  // One sub-frame per 2 ms physics step, and a coarser sampling.
  for (const auto& [exposure_ms, subframes] : {std::pair{60.0, 31}, {120.0, 61}, {120.0, 13}}) {
    SCOPED_TRACE(::testing::Message()
                 << "exposure " << exposure_ms << " ms, " << subframes << " sub-frames");
    const auto blur = CreateExposureBlur({.exposure_ms = exposure_ms, .subframes = subframes});
    Frame frame = RenderNow();
    frame.image = frame.image.clone();
    const double t0 = ToSeconds(world_->time());
    const auto records = Apply(*blur, frame);
    ASSERT_EQ(records.size(), 1u);
    ASSERT_EQ(records[0].params.back().name, "applied");
    EXPECT_EQ(records[0].params.back().value, 1);
    // The streak is the lit span less the target's own width.
    const auto [b0, b1] = LitSpan(frame.image, row, 2);
    const double streak = (b1 - b0 + 1) - sharp_width;
    const double expected = TargetColumn(sharp.camera_model, t0 + exposure_ms / 1000) -
                            TargetColumn(sharp.camera_model, t0);
    EXPECT_GT(expected, 20);  // a streak worth measuring
    EXPECT_NEAR(streak, expected, 0.1 * expected);
    // The streak's brightness falls to 1/n at its ends, not to the sharp value.
    EXPECT_LT(frame.image.at<cv::Vec3b>(row, b1)[1], sharp.image.at<cv::Vec3b>(row, s0 + 2)[1] / 2);
  }
}

TEST_F(SubframeTest, LookAheadLeavesThePhysicsUntouched) {
  speed_ = kSpeed;
  Build(speed_);
  ASSERT_TRUE(world_);
  world_->SetMotorCommands(0, {2, 2.5, 2, 2.5});  // something is moving
  for (int i = 0; i < 20; ++i) world_->Step();
  std::vector<double> qpos(world_->data()->qpos, world_->data()->qpos + world_->model()->nq);
  std::vector<double> qvel(world_->data()->qvel, world_->data()->qvel + world_->model()->nv);
  const Tick t = world_->time();
  Frame frame = RenderNow();
  const auto blur = CreateExposureBlur({.exposure_ms = 30, .subframes = 6});
  Apply(*blur, frame);
  EXPECT_EQ(world_->time(), t);
  EXPECT_EQ(std::vector<double>(world_->data()->qpos, world_->data()->qpos + world_->model()->nq),
            qpos);
  EXPECT_EQ(std::vector<double>(world_->data()->qvel, world_->data()->qvel + world_->model()->nv),
            qvel);
  EXPECT_EQ(source_->renders(), 5);
  EXPECT_EQ(source_->steps(), 15);
}

TEST_F(SubframeTest, StaticSceneIsUnchanged) {
  speed_ = 0;
  Build(0);
  ASSERT_TRUE(world_);
  const Frame sharp = RenderNow();
  Frame frame = RenderNow();
  frame.image = frame.image.clone();
  Apply(*CreateExposureBlur({.exposure_ms = 20, .subframes = 6}), frame);
  EXPECT_EQ(cv::norm(frame.image, sharp.image, cv::NORM_INF), 0);
  Apply(*CreateRollingShutter({.readout_ms = 20, .bands = 8}), frame);
  EXPECT_EQ(cv::norm(frame.image, sharp.image, cv::NORM_INF), 0);
}

TEST_F(SubframeTest, RollingShutterShearsAMovingTarget) {
  speed_ = kSpeed;
  Build(speed_);
  ASSERT_TRUE(world_);
  Frame frame = RenderNow();
  frame.image = frame.image.clone();
  const double t0 = ToSeconds(world_->time());
  const double readout_ms = 60;
  const int bands = 12;
  Apply(*CreateRollingShutter({.readout_ms = readout_ms, .bands = bands}), frame);
  // Rows of the target (it spans rows ~100..140): each band shows it where it
  // was when that band was read.
  int checked = 0;
  for (int b = 0; b < bands; ++b) {
    const int r0 = kHeight * b / bands, r1 = kHeight * (b + 1) / bands;
    const int row = (r0 + r1) / 2;
    const auto [c0, c1] = LitSpan(frame.image, row, 20);
    if (c0 < 0) continue;
    const double t = t0 + readout_ms / 1000 * (b + 0.5) / bands;
    // Band instants are rounded to the 2 ms step: allow its image motion.
    const double step_px =
        TargetColumn(frame.camera_model, 0.002) - TargetColumn(frame.camera_model, 0);
    EXPECT_NEAR(0.5 * (c0 + c1), TargetColumn(frame.camera_model, t), 1.0 + step_px)
        << "band " << b;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(SubframeInjectorsTest, WithoutASourceTheFrameIsLeftAlone) {
  Frame frame;
  frame.image = cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  const cv::Mat before = frame.image.clone();
  for (const auto& injector : {CreateExposureBlur({}), CreateRollingShutter({})}) {
    Rng rng(1, "inject." + injector->name());
    std::vector<InjectionRecord> records;
    InjectContext ctx{rng, nullptr, &records};
    injector->Apply(frame, ctx);
    EXPECT_EQ(cv::norm(frame.image, before, cv::NORM_INF), 0);
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].params.back().name, "applied");
    EXPECT_EQ(records[0].params.back().value, 0);
    EXPECT_TRUE(injector->needs().subframes);
  }
}

TEST(SubframeInjectorsTest, ValidateRejectsBadOptions) {
  EXPECT_TRUE(ExposureBlurOptions{}.Validate().ok());
  EXPECT_TRUE(RollingShutterOptions{}.Validate().ok());
  EXPECT_FALSE((ExposureBlurOptions{.exposure_ms = 0}).Validate().ok());
  EXPECT_FALSE((ExposureBlurOptions{.exposure_ms = NAN}).Validate().ok());
  EXPECT_FALSE((ExposureBlurOptions{.subframes = 1}).Validate().ok());
  EXPECT_FALSE((RollingShutterOptions{.readout_ms = -3}).Validate().ok());
  EXPECT_FALSE((RollingShutterOptions{.bands = 1}).Validate().ok());
  const Status st = ExposureBlurOptions{.subframes = 1}.Validate();
  EXPECT_EQ(st.message(), "exposure_blur: subframes must be in [2, 64], got 1");
}

}  // namespace
}  // namespace uavtb::render
