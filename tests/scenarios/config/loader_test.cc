// Scenario loader and validator: the shipped scenarios load with the values
// they promise, and every class of input error is one message naming the
// file, the exact line and the full key path.
#include "uavtb/scenarios/loader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

namespace uavtb::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir(UAVTB_SOURCE_DIR);

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Heading of the horizontal direction a -> b, degrees.
double HeadingDeg(const Vec3& a, const Vec3& b) {
  return std::atan2(b.y() - a.y(), b.x() - a.x()) * 180.0 / std::numbers::pi;
}

// A valid scenario; the line numbers in the expected messages below refer to it.
constexpr char kValid[] = R"(name: test-run
duration: 30
world: world.xml
vehicle_template: quad.xml
vehicles:
  - name: leader
    start: {position: [0, 0, 30]}
    path:
      - {position: [100, 0, 30], speed: 6}
  - name: follower
    start:
      position: [-20, 0, 30]
      yaw_deg: 0
cameras:
  - name: nose
    vehicle: follower
    fovy_deg: 60
    rate_hz: 15
    perception:
      target: leader
controllers:
  - type: formation
    vehicle: follower
    camera: nose
events:
  - {type: camera_blackout, camera: follower/nose, from: 10, to: 12}
expectations:
  - {metric: formation_error_rms, max: 1.5}
)";

// Each test gets a folder holding the files kValid names (world.xml, quad.xml)
// and its own data root, so messages that list searched paths are exact.
class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("uavtb_loader_test_" + std::to_string(::getpid()) + "_" + info->name());
    data_ = dir_ / "data";
    fs::create_directories(data_ / "worlds");
    Write(dir_ / "world.xml", "<mujoco/>\n");
    Write(dir_ / "quad.xml", "<mujoco/>\n");
    if (const char* old = std::getenv("UAVTB_DATA_DIR")) old_data_dir_ = old;
    ::setenv("UAVTB_DATA_DIR", data_.c_str(), 1);
  }
  void TearDown() override {
    if (old_data_dir_) {
      ::setenv("UAVTB_DATA_DIR", old_data_dir_->c_str(), 1);
    } else {
      ::unsetenv("UAVTB_DATA_DIR");
    }
    fs::remove_all(dir_);
  }

  static void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

  StatusOr<Scenario> Load(const std::string& text) {
    return LoadScenarioText(text, "s.yaml", dir_);
  }
  // The message for an invalid scenario (empty and a test failure if it loads).
  std::string Error(const std::string& text) {
    const StatusOr<Scenario> s = Load(text);
    EXPECT_FALSE(s.ok()) << "loaded:\n" << text;
    return s.ok() ? std::string() : s.status().message();
  }
  // Replaces the first `from` in `text` by `to`.
  static void Replace(std::string& text, const std::string& from, const std::string& to) {
    const std::size_t pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
  }
  // kValid with the first `from` replaced by `to`.
  static std::string Valid(const std::string& from, const std::string& to) {
    std::string text = kValid;
    Replace(text, from, to);
    return text;
  }

  fs::path dir_, data_;
  std::optional<std::string> old_data_dir_;
};

// ---------------------------------------------------------------- valid input

TEST(DefaultScenarioTest, LoadsWithTheDocumentedValues) {
  const StatusOr<Scenario> r = LoadDefaultScenario();
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Scenario& s = r.value();
  EXPECT_EQ(s.source, "<default:scenarios/leader_follower.yaml>");
  EXPECT_EQ(s.name, "leader_follower");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.duration_s, 60);
  EXPECT_DOUBLE_EQ(s.physics_dt_s, 0.002);
  EXPECT_DOUBLE_EQ(s.metrics_after_s, 5);
  EXPECT_EQ(s.world_file, (DataRoot() / "worlds" / "open_field.xml").lexically_normal());
  EXPECT_EQ(s.vehicle_template, (DataRoot() / "worlds" / "quadrotor.xml").lexically_normal());

  ASSERT_EQ(s.vehicles.size(), 2u);
  const VehicleConfig& leader = s.vehicles[0];
  const VehicleConfig& follower = s.vehicles[1];
  EXPECT_EQ(leader.name, "leader");
  EXPECT_EQ(leader.start_pos, Vec3(0, 0, 30));
  EXPECT_DOUBLE_EQ(leader.start_yaw_deg, 0);
  ASSERT_EQ(leader.path.size(), 2u);
  EXPECT_EQ(leader.path[0].p_world, Vec3(150, 0, 30));
  double length_m = 0;
  Vec3 from = leader.start_pos;
  for (const sim::Waypoint& wp : leader.path) {
    EXPECT_DOUBLE_EQ(wp.speed_mps, 6);
    length_m += (wp.p_world - from).norm();
    from = wp.p_world;
  }
  EXPECT_GE(length_m / 6.0, 55.0) << "the leader should fly most of the 60 s";
  const double turn_deg = HeadingDeg(leader.path[0].p_world, leader.path[1].p_world);
  EXPECT_GE(turn_deg, 30);
  EXPECT_LE(turn_deg, 50);

  EXPECT_EQ(follower.name, "follower");
  EXPECT_EQ(follower.start_pos, Vec3(-20, 0, 30));
  EXPECT_TRUE(follower.path.empty());
  EXPECT_NE(follower.livery_rgb, leader.livery_rgb);

  ASSERT_EQ(s.cameras.size(), 1u);
  const CameraConfig& nose = s.cameras[0];
  EXPECT_EQ(nose.name, "nose");
  EXPECT_EQ(nose.mount.name, "nose");
  EXPECT_EQ(nose.vehicle, "follower");
  EXPECT_EQ(nose.mount.width, 640);
  EXPECT_EQ(nose.mount.height, 480);
  EXPECT_DOUBLE_EQ(nose.mount.fovy_deg, 60);
  EXPECT_DOUBLE_EQ(nose.rate_hz, 15);
  EXPECT_EQ(nose.mount.pos_body, Vec3(0.15, 0, 0));
  EXPECT_GT(nose.mount.rpy_deg.y(), 0);  // pitched up a little
  EXPECT_LE(nose.mount.rpy_deg.y(), 5);
  ASSERT_TRUE(nose.perception.has_value());
  EXPECT_EQ(nose.perception->pipeline, "color_blob");
  EXPECT_DOUBLE_EQ(nose.perception->latency_ms, 30);
  EXPECT_EQ(nose.perception->target, "leader");

  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].type, "formation");
  EXPECT_EQ(s.controllers[0].vehicle, "follower");
  EXPECT_EQ(s.controllers[0].camera, "nose");
  EXPECT_DOUBLE_EQ(s.controllers[0].rate_hz, 50);
  EXPECT_EQ(s.controllers[0].formation.offset_leader_frame, Vec3(-20, 0, 0));

  EXPECT_TRUE(s.events.empty());
  ASSERT_EQ(s.expectations.size(), 3u);
  EXPECT_EQ(s.expectations[0].metric, "formation_error_rms");
  EXPECT_EQ(s.expectations[0].max, 1.5);
  EXPECT_FALSE(s.expectations[0].min.has_value());
  EXPECT_EQ(s.expectations[1].metric, "formation_error_max");
  EXPECT_EQ(s.expectations[1].max, 4.0);
  EXPECT_EQ(s.expectations[2].metric, "longest_lost_s");
  EXPECT_EQ(s.expectations[2].max, 0.5);
  EXPECT_EQ(s.output.video_camera, "follower/nose");
}

TEST(DefaultScenarioTest, CompiledInTextIsTheFile) {
  EXPECT_EQ(DefaultScenarioText(), ReadFile(kSourceDir / "scenarios" / "leader_follower.yaml"));
}

TEST(DefaultScenarioTest, FileLoadsLikeTheCompiledInText) {
  const StatusOr<Scenario> r = LoadScenarioFile(kSourceDir / "scenarios" / "leader_follower.yaml");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->source, kSourceDir / "scenarios" / "leader_follower.yaml");
  EXPECT_EQ(r->name, "leader_follower");
}

TEST(ShippedScenariosTest, FastFliesAt8WithA60DegreePathChangeAndTheSameBounds) {
  const StatusOr<Scenario> base = LoadDefaultScenario();
  const StatusOr<Scenario> r =
      LoadScenarioFile(kSourceDir / "scenarios" / "leader_follower_fast.yaml");
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(base.ok()) << base.status().message();
  const Scenario& s = r.value();
  EXPECT_EQ(s.name, "leader_follower_fast");
  for (const sim::Waypoint& wp : s.vehicles[0].path) EXPECT_DOUBLE_EQ(wp.speed_mps, 8);
  ASSERT_EQ(s.events.size(), 1u);
  const EventConfig& e = s.events[0];
  EXPECT_EQ(e.type, EventConfig::Type::kPathChange);
  EXPECT_EQ(e.vehicle, "leader");
  EXPECT_GT(e.at_s, 0.3 * s.duration_s);
  EXPECT_LT(e.at_s, 0.7 * s.duration_s);
  ASSERT_FALSE(e.path.empty());
  EXPECT_DOUBLE_EQ(e.path[0].speed_mps, 8);
  // Where the leader is at the change (flying east at 8 m/s from the origin).
  const Vec3 at(8.0 * e.at_s, 0, 30);
  EXPECT_NEAR(HeadingDeg(at, e.path[0].p_world), 60, 5);
  ASSERT_EQ(s.expectations.size(), base->expectations.size());
  for (std::size_t i = 0; i < s.expectations.size(); ++i) {
    EXPECT_EQ(s.expectations[i].metric, base->expectations[i].metric);
    EXPECT_EQ(s.expectations[i].min, base->expectations[i].min);
    EXPECT_EQ(s.expectations[i].max, base->expectations[i].max);
  }
}

TEST(ShippedScenariosTest, BlackoutCoversTheNoseCameraAndExpectsTheTrackLost) {
  const StatusOr<Scenario> r =
      LoadScenarioFile(kSourceDir / "scenarios" / "leader_follower_blackout.yaml");
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Scenario& s = r.value();
  EXPECT_EQ(s.name, "leader_follower_blackout");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].type, EventConfig::Type::kCameraBlackout);
  EXPECT_EQ(s.events[0].camera, "follower/nose");
  EXPECT_DOUBLE_EQ(s.events[0].from_s, 20);
  EXPECT_DOUBLE_EQ(s.events[0].to_s, 26);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].metric, "longest_lost_s");
  EXPECT_EQ(s.expectations[0].min, 3.0);
}

TEST(KnownMetricsTest, ListsTheDocumentedMetricsOnce) {
  const std::vector<std::string>& m = KnownMetrics();
  EXPECT_EQ(m.size(), 9u);
  for (const char* name :
       {"formation_error_rms", "formation_error_max", "longest_lost_s", "time_lost_s",
        "time_tracked_fraction", "range_error_rms", "bearing_error_rms_deg",
        "final_formation_error", "turn_detection_delay_s"}) {
    EXPECT_EQ(std::count(m.begin(), m.end(), name), 1) << name;
  }
  const std::string docs = ReadFile(kSourceDir / "docs" / "scenarios.md");
  for (const std::string& name : m) {
    EXPECT_NE(docs.find("`" + name + "`"), std::string::npos) << name << " is not documented";
  }
}

// Every options field can be overridden from a scenario (the tables in
// scenarios/src/loader.cc, documented in docs/scenarios.md). A struct's size
// changes when a field is added to it: add the field there, then update the
// count here.
TEST(OptionTablesTest, CoverEveryOptionsField) {
  constexpr const char* kHint = ": add the new field to loader.cc's table and docs/scenarios.md";
  EXPECT_EQ(sizeof(sim::AutopilotOptions), 29 * sizeof(double)) << "AutopilotOptions" << kHint;
  EXPECT_EQ(sizeof(perception::ColorBlobOptions), 9 * sizeof(int) + 4 + sizeof(double))
      << "ColorBlobOptions" << kHint;
  EXPECT_EQ(sizeof(perception::LeaderTrackerOptions), 12 * sizeof(double))
      << "LeaderTrackerOptions" << kHint;
  EXPECT_EQ(sizeof(control::FormationOptions), sizeof(Vec3) + 13 * sizeof(double))
      << "FormationOptions" << kHint;
  EXPECT_EQ(sizeof(sim::WindOptions), sizeof(Vec3) + 3 * sizeof(double)) << "WindOptions" << kHint;
  // Injector options (option_fields.h and docs/injectors.md).
  EXPECT_EQ(sizeof(render::GaussianNoiseOptions), 2 * sizeof(double));
  EXPECT_EQ(sizeof(render::SpeckleNoiseOptions), sizeof(double));
  EXPECT_EQ(sizeof(render::MotionBlurOptions), 2 * sizeof(double));  // int + padding, double
  EXPECT_EQ(sizeof(render::ExposureBlurOptions), 2 * sizeof(double));
  EXPECT_EQ(sizeof(render::RollingShutterOptions), 2 * sizeof(double));
  EXPECT_EQ(sizeof(render::DeadPixelsOptions), 2 * sizeof(double));
  EXPECT_EQ(sizeof(render::FixedPatternNoiseOptions), 3 * sizeof(double));
  EXPECT_EQ(sizeof(render::OcclusionOptions), 3 * sizeof(double) + sizeof(std::string));
  EXPECT_EQ(sizeof(render::FrameDropOptions), sizeof(double));
  EXPECT_EQ(sizeof(render::FrameFreezeOptions), 2 * sizeof(double));
  EXPECT_EQ(sizeof(render::LatencyJitterOptions), sizeof(double));
  EXPECT_EQ(sizeof(render::DefocusOptions), sizeof(double));
  EXPECT_EQ(sizeof(render::LensDistortionOptions), 4 * sizeof(double));
  EXPECT_EQ(sizeof(render::VignettingOptions), sizeof(double));
  EXPECT_EQ(sizeof(render::GammaExposureOptions), 2 * sizeof(double));
  EXPECT_EQ(sizeof(render::IlluminationChangeOptions), 6 * sizeof(double));
  EXPECT_EQ(sizeof(render::JpegOptions), sizeof(int));
}

TEST_F(LoaderTest, ValidScenarioGetsItsValuesAndTheDefaults) {
  const StatusOr<Scenario> r = Load(kValid);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Scenario& s = r.value();
  EXPECT_EQ(s.source, "s.yaml");
  EXPECT_EQ(s.name, "test-run");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_TRUE(s.seeds.empty());
  EXPECT_DOUBLE_EQ(s.duration_s, 30);
  EXPECT_DOUBLE_EQ(s.physics_dt_s, 0.002);
  EXPECT_DOUBLE_EQ(s.metrics_after_s, 5);
  EXPECT_EQ(s.world_file, dir_ / "world.xml");
  EXPECT_EQ(s.vehicle_template, dir_ / "quad.xml");
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].line, 6);
  EXPECT_EQ(s.vehicles[1].line, 10);
  EXPECT_EQ(s.vehicles[0].type, "quadrotor");
  EXPECT_EQ(s.vehicles[0].livery_rgb, Vec3(1.0, 0.35, 0.0));
  ASSERT_EQ(s.vehicles[0].path.size(), 1u);
  EXPECT_EQ(s.vehicles[0].path[0].p_world, Vec3(100, 0, 30));
  EXPECT_EQ(s.vehicles[1].start_pos, Vec3(-20, 0, 30));
  const sim::AutopilotOptions default_ap;
  EXPECT_EQ(s.vehicles[1].autopilot.kp_pos, default_ap.kp_pos);
  ASSERT_EQ(s.cameras.size(), 1u);
  const CameraConfig& c = s.cameras[0];
  EXPECT_EQ(c.line, 15);
  EXPECT_EQ(c.mount.pos_body, Vec3(0.15, 0, 0));
  EXPECT_EQ(c.mount.rpy_deg, Vec3::Zero());
  EXPECT_EQ(c.mount.width, 640);
  EXPECT_EQ(c.mount.height, 480);
  EXPECT_FALSE(c.depth);
  EXPECT_FALSE(c.segmentation);
  ASSERT_TRUE(c.perception.has_value());
  EXPECT_EQ(c.perception->pipeline, "color_blob");
  EXPECT_DOUBLE_EQ(c.perception->latency_ms, 30);
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].line, 22);
  EXPECT_DOUBLE_EQ(s.controllers[0].rate_hz, 50);
  EXPECT_EQ(s.controllers[0].formation.offset_leader_frame, Vec3(-20, 0, 0));
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].line, 26);
  EXPECT_EQ(s.events[0].type, EventConfig::Type::kCameraBlackout);
  EXPECT_EQ(s.events[0].camera, "follower/nose");
  EXPECT_DOUBLE_EQ(s.events[0].from_s, 10);
  EXPECT_DOUBLE_EQ(s.events[0].to_s, 12);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].line, 28);
  EXPECT_TRUE(s.output.video);
  EXPECT_DOUBLE_EQ(s.output.record_rate_hz, 50);
  EXPECT_EQ(s.output.video_camera, "follower/nose");  // the first camera with perception
}

TEST_F(LoaderTest, OverridesReachTheOptionsStructs) {
  std::string text = kValid;
  Replace(text, "    path:\n",
          "    autopilot: {kp_pos: 2.5, kd_vel_z: 0, drag_feedforward: false}\n    path:\n");
  Replace(text, "      target: leader\n",
          "      target: leader\n      latency_ms: 45\n"
          "      detector: {h_min: 0, merge_gap_px: 9}\n"
          "      tracker: {coast_s: 2, quad_x_aspect: false}\n");
  Replace(text, "    camera: nose\n",
          "    camera: nose\n    rate_hz: 25\n    offset: [-10, 5, 2]\n"
          "    gains: {kp: 0.8, heading_rate_ff: 0.5}\n    limits: {max_speed: 9, "
          "max_extrapolation_s: 0.2}\n"
          "    lost: {hold_s: 3}\n");
  text += "seeds: [4, 5, 6]\nseed: 7\noutput: {video: false, record_rate_hz: 25}\n";
  const StatusOr<Scenario> r = Load(text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Scenario& s = r.value();
  EXPECT_EQ(s.vehicles[0].autopilot.kp_pos, 2.5);
  EXPECT_EQ(s.vehicles[0].autopilot.kd_vel_z, 0.0);
  EXPECT_FALSE(s.vehicles[0].autopilot.drag_feedforward);
  const PerceptionConfig& p = *s.cameras[0].perception;
  EXPECT_DOUBLE_EQ(p.latency_ms, 45);
  EXPECT_EQ(p.color_blob.detector.h_min, 0);
  EXPECT_EQ(p.color_blob.detector.merge_gap_px, 9);
  EXPECT_EQ(p.color_blob.detector.h_max, perception::ColorBlobOptions().h_max);
  EXPECT_DOUBLE_EQ(p.color_blob.tracker.coast_s, 2);
  EXPECT_FALSE(p.color_blob.tracker.quad_x_aspect);
  const ControllerConfig& c = s.controllers[0];
  EXPECT_DOUBLE_EQ(c.rate_hz, 25);
  EXPECT_EQ(c.formation.offset_leader_frame, Vec3(-10, 5, 2));
  EXPECT_DOUBLE_EQ(c.formation.kp, 0.8);
  EXPECT_DOUBLE_EQ(c.formation.heading_rate_ff, 0.5);
  EXPECT_DOUBLE_EQ(c.formation.ki, control::FormationOptions().ki);
  EXPECT_DOUBLE_EQ(c.formation.max_speed, 9);
  EXPECT_DOUBLE_EQ(c.formation.max_extrapolation_s, 0.2);
  EXPECT_DOUBLE_EQ(c.formation.lost_hold_s, 3);
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{4, 5, 6}));
  EXPECT_EQ(s.seed, 7u);
  EXPECT_FALSE(s.output.video);
  EXPECT_DOUBLE_EQ(s.output.record_rate_hz, 25);
}

TEST_F(LoaderTest, WindIsLightGustsByDefaultCalmOrConfigured) {
  StatusOr<Scenario> r = Load(kValid);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->wind.has_value());
  EXPECT_EQ(r->wind->gust_sigma_xy, sim::WindOptions().gust_sigma_xy);
  r = Load(Valid("duration: 30\n", "duration: 30\nwind: calm\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->wind.has_value());
  r = Load(Valid("duration: 30\n", "duration: 30\nwind: {mean: [3, -1, 0], gust_tau_s: 5}\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->wind.has_value());
  EXPECT_EQ(r->wind->mean_world, Vec3(3, -1, 0));
  EXPECT_DOUBLE_EQ(r->wind->gust_tau_s, 5);
  EXPECT_EQ(r->wind->gust_sigma_z, sim::WindOptions().gust_sigma_z);
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nwind: strong\n")),
            "s.yaml:3: key 'wind': expected a mapping or 'calm', got 'strong'");
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nwind: {gust_tau_s: 0}\n")),
            "s.yaml:3: key 'wind.gust_tau_s': gust_tau_s must be > 0, got 0");
}

TEST_F(LoaderTest, EnvironmentLoadsAndIsCheckedAgainstTheWorld) {
  StatusOr<Scenario> r = Load(kValid);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->environment.changes_anything());
  // The shipped field: a sun and the materials ground, ploughed, meadow, gravel.
  const std::string field = "world: " + (kSourceDir / "worlds" / "open_field.xml").string();
  const auto with = [&](const std::string& environment) {
    return Valid("world: world.xml", field + "\nenvironment: " + environment);
  };
  r =
      Load(with("{time_of_day_h: 16.5, latitude_deg: 50, "
                "sun_intensity: 0.8, ambient: 1.1, ground: meadow, ground_tint: [1, 0.9, 0.8]}"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->environment.time_of_day_h, 16.5);
  EXPECT_EQ(r->environment.latitude_deg, 50);
  EXPECT_EQ(r->environment.sun_intensity, 0.8);
  EXPECT_EQ(r->environment.ambient, 1.1);
  EXPECT_EQ(r->environment.ground, "meadow");
  EXPECT_EQ(r->environment.ground_tint, Vec3(1, 0.9, 0.8));
  EXPECT_EQ(Error(with("{ground: lava}")),
            "s.yaml:4: key 'environment.ground': the world has no material 'lava'");
  // The test's own world has neither a sun nor a material 'ground'.
  EXPECT_EQ(
      Error(Valid("duration: 30\n", "duration: 30\nenvironment: {ground: gravel}\n")),
      "s.yaml:3: key 'environment.ground': the world has no material 'ground' (the ground's)");
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nenvironment: {time_of_day_h: 4}\n"))
                .rfind("s.yaml:3: key 'environment.time_of_day_h': the sun is ", 0),
            0u);
  EXPECT_EQ(Error(Valid("duration: 30\n",
                        "duration: 30\nenvironment: {time_of_day_h: 10, sun_elevation_deg: 20}\n")),
            "s.yaml:3: key 'environment.time_of_day_h': give either a time of day or sun angles, "
            "not both");
  r = Load(Valid("duration: 30\n", "duration: 30\nmsaa_samples: 0\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->msaa_samples, 0);
  EXPECT_FALSE(Load(kValid)->msaa_samples.has_value());
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nmsaa_samples: 32\n")),
            "s.yaml:3: key 'msaa_samples': msaa_samples must be <= 16, got 32");
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nenvironment: {sun_intensity: 5}\n")),
            "s.yaml:3: key 'environment.sun_intensity': sun_intensity must be <= 3, got 5");
}

TEST_F(LoaderTest, ActorsAndOtherEventsLoad) {
  std::string text = kValid;
  text +=
      "actors:\n"
      "  - name: balloon\n"
      "    shape: sphere\n"
      "    size: [1, 1, 1]\n"
      "    rgb: [0.2, 0.2, 0.8]\n"
      "    path: [{t: 0, position: [50, 10, 35]}, {t: 20, position: [60, 10, 35]}]\n";
  Replace(text, "events:\n",
          "events:\n"
          "  - {type: leader_loss, vehicle: leader, from: 20, to: 22}\n"
          "  - {type: path_change, at: 15, vehicle: leader, path: [{position: [0, 50, 30]}]}\n");
  const StatusOr<Scenario> r = Load(text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->actors.size(), 1u);
  EXPECT_EQ(r->actors[0].shape, "sphere");
  EXPECT_EQ(r->actors[0].times_s, (std::vector<double>{0, 20}));
  EXPECT_EQ(r->actors[0].positions[1], Vec3(60, 10, 35));
  ASSERT_EQ(r->events.size(), 3u);
  EXPECT_EQ(r->events[0].type, EventConfig::Type::kLeaderLoss);
  EXPECT_EQ(r->events[0].vehicle, "leader");
  EXPECT_EQ(r->events[1].type, EventConfig::Type::kPathChange);
  EXPECT_DOUBLE_EQ(r->events[1].at_s, 15);
  ASSERT_EQ(r->events[1].path.size(), 1u);
  EXPECT_DOUBLE_EQ(r->events[1].path[0].speed_mps, 6);
}

TEST_F(LoaderTest, FilesResolveBesideTheScenarioThenInTheDataRootThenAbsolute) {
  Write(data_ / "worlds" / "other.xml", "<mujoco/>\n");
  StatusOr<Scenario> r = Load(Valid("world: world.xml", "world: other.xml"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->world_file, data_ / "worlds" / "other.xml");
  // The default vehicle template comes from the data root.
  Write(data_ / "worlds" / "quadrotor.xml", "<mujoco/>\n");
  r = Load(Valid("vehicle_template: quad.xml\n", ""));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->vehicle_template, data_ / "worlds" / "quadrotor.xml");
  // Beside the scenario wins over the data root.
  Write(data_ / "worlds" / "world.xml", "<mujoco/>\n");
  r = Load(kValid);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->world_file, dir_ / "world.xml");
  const fs::path absolute = data_ / "worlds" / "other.xml";
  r = Load(Valid("world: world.xml", "world: " + absolute.string()));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->world_file, absolute);
}

TEST_F(LoaderTest, DataRootIsTheEnvironmentVariableElseTheSourceTree) {
  EXPECT_EQ(DataRoot(), data_);
  ::unsetenv("UAVTB_DATA_DIR");
  EXPECT_EQ(DataRoot(), kSourceDir);
}

// ------------------------------------------------------- errors: exact messages

TEST_F(LoaderTest, TypoedKeySuggestsTheClosestKey) {
  EXPECT_EQ(Error(Valid("vehicles:", "vehicels:")),
            "s.yaml:5: key 'vehicels': unknown key 'vehicels' (did you mean 'vehicles'?)");
  EXPECT_EQ(Error(Valid("yaw_deg: 0", "yaw_dge: 0")),
            "s.yaml:13: key 'vehicles[1].start.yaw_dge': unknown key 'yaw_dge' "
            "(did you mean 'yaw_deg'?)");
}

TEST_F(LoaderTest, UnknownKeyFarFromAnyListsTheKnownKeys) {
  EXPECT_EQ(Error(Valid("    fovy_deg: 60\n", "    fovy_deg: 60\n    zoom: 2\n")),
            "s.yaml:18: key 'cameras[0].zoom': unknown key 'zoom' (known: name, vehicle, mode, ir, "
            "mount, fovy_deg, width, height, rate_hz, depth, segmentation, injectors, perception)");
}

TEST_F(LoaderTest, NegativeRate) {
  EXPECT_EQ(Error(Valid("rate_hz: 15", "rate_hz: -5")),
            "s.yaml:18: key 'cameras[0].rate_hz': rate_hz must be > 0, got -5");
}

TEST_F(LoaderTest, RateFasterThanThePhysics) {
  EXPECT_EQ(Error(Valid("rate_hz: 15", "rate_hz: 600")),
            "s.yaml:18: key 'cameras[0].rate_hz': rate_hz 600 is faster than the physics rate "
            "(500 Hz, physics_dt 0.002)");
}

TEST_F(LoaderTest, WrongTypes) {
  EXPECT_EQ(Error(Valid("duration: 30", "duration: abc")),
            "s.yaml:2: key 'duration': expected a number, got 'abc'");
  EXPECT_EQ(Error(Valid("duration: 30", "duration: \"30\"")),
            "s.yaml:2: key 'duration': expected a number, got the string '30'");
  EXPECT_EQ(Error(Valid("position: [-20, 0, 30]", "position: [-20, x, 30]")),
            "s.yaml:12: key 'vehicles[1].start.position[1]': expected a number, got 'x'");
  EXPECT_EQ(Error(Valid("position: [-20, 0, 30]", "position: [-20, 0]")),
            "s.yaml:12: key 'vehicles[1].start.position': expected a list of 3 numbers, got 2 "
            "items");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    depth: yes\n")),
            "s.yaml:19: key 'cameras[0].depth': expected true or false, got 'yes'");
  EXPECT_EQ(Error(Valid("cameras:\n  - name: nose", "cameras:\n  - name: [nose]")),
            "s.yaml:15: key 'cameras[0].name': expected a string, got a list");
  EXPECT_EQ(Error(Valid("    start:\n      position: [-20, 0, 30]\n      yaw_deg: 0\n",
                        "    start: 5\n")),
            "s.yaml:11: key 'vehicles[1].start': expected a mapping, got '5'");
  EXPECT_EQ(Error(Valid("name: test-run\n", "name: test-run\nseed: -1\n")),
            "s.yaml:2: key 'seed': expected a non-negative integer, got '-1'");
}

TEST_F(LoaderTest, OutOfRangeValues) {
  EXPECT_EQ(Error(Valid("fovy_deg: 60", "fovy_deg: 179")),
            "s.yaml:17: key 'cameras[0].fovy_deg': fovy_deg must be < 179, got 179");
  EXPECT_EQ(Error(Valid("speed: 6", "speed: 31")),
            "s.yaml:9: key 'vehicles[0].path[0].speed': speed must be <= 30, got 31");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    width: 8\n")),
            "s.yaml:19: key 'cameras[0].width': width must be >= 16, got 8");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    width: 640.5\n")),
            "s.yaml:19: key 'cameras[0].width': expected an integer, got '640.5'");
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nphysics_dt: 0.02\n")),
            "s.yaml:3: key 'physics_dt': physics_dt must be <= 0.01, got 0.02");
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nmetrics_after: 30\n")),
            "s.yaml:3: key 'metrics_after': metrics_after must be < 30, got 30");
  EXPECT_EQ(Error(Valid("duration: 30", "duration: 0")),
            "s.yaml:2: key 'duration': duration must be > 0, got 0");
  EXPECT_EQ(Error(Valid("start: {position: [0, 0, 30]}",
                        "start: {position: [0, 0, 30]}\n    livery: [1, 0.5, 2]")),
            "s.yaml:8: key 'vehicles[0].livery[2]': livery[2] must be <= 1, got 2");
}

TEST_F(LoaderTest, MissingRequiredKeyIsReportedAtItsParentMapping) {
  EXPECT_EQ(Error(Valid("duration: 30\n", "")),
            "s.yaml:1: key 'duration': required key is missing");
  EXPECT_EQ(Error(Valid("target: leader", "latency_ms: 20")),
            "s.yaml:19: key 'cameras[0].perception.target': required key is missing");
  EXPECT_EQ(Error(Valid("      position: [-20, 0, 30]\n", "")),
            "s.yaml:11: key 'vehicles[1].start.position': required key is missing");
}

TEST_F(LoaderTest, EmptyValuesAndEmptyLists) {
  EXPECT_EQ(Error(Valid("expectations:\n  - {metric: formation_error_rms, max: 1.5}\n",
                        "expectations:\n")),
            "s.yaml:27: key 'expectations': expected a list, got an empty value");
  EXPECT_EQ(Error("name: a\nduration: 1\nworld: world.xml\nvehicle_template: quad.xml\n"
                  "vehicles: []\n"),
            "s.yaml:5: key 'vehicles': vehicles must not be empty");
}

TEST_F(LoaderTest, DefaultScenarioResolvesAgainstTheDataRoot) {
  // The fixture's data root has no worlds/open_field.xml.
  const StatusOr<Scenario> r = LoadDefaultScenario();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(),
            "<default:scenarios/leader_follower.yaml>:11: key 'world': world file "
            "'open_field.xml' not found (looked in " +
                (data_ / "scenarios" / "open_field.xml").string() + ", " +
                (data_ / "worlds" / "open_field.xml").string() + ")");
}

TEST_F(LoaderTest, DuplicateKeyInAMapping) {
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nduration: 40\n")),
            "s.yaml:3: key 'duration': duplicate key (first given at line 2)");
}

TEST_F(LoaderTest, BadNames) {
  EXPECT_EQ(Error(Valid("name: test-run", "name: test run")),
            "s.yaml:1: key 'name': name must match [A-Za-z0-9_-]+, got 'test run'");
  EXPECT_EQ(Error(Valid("  - name: leader", "  - name: lead-er")),
            "s.yaml:6: key 'vehicles[0].name': name must match [A-Za-z0-9_]+, got 'lead-er'");
}

TEST_F(LoaderTest, MissingWorldFileListsWhereItLooked) {
  EXPECT_EQ(Error(Valid("world: world.xml", "world: nope.xml")),
            "s.yaml:3: key 'world': world file 'nope.xml' not found (looked in " +
                (dir_ / "nope.xml").string() + ", " + (data_ / "worlds" / "nope.xml").string() +
                ")");
  EXPECT_EQ(Error(Valid("vehicle_template: quad.xml\n", "")),
            "s.yaml:1: key 'vehicle_template': vehicle template file 'quadrotor.xml' not found "
            "(looked in " +
                (dir_ / "quadrotor.xml").string() + ", " +
                (data_ / "worlds" / "quadrotor.xml").string() + ")");
}

TEST_F(LoaderTest, NotYaml) {
  const fs::path p = dir_ / "bad.yaml";
  Write(p, "name: x\nvehicles: [1, 2\nduration: 3\n");
  const StatusOr<Scenario> r = LoadScenarioFile(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(),
            p.string() + ":3: not valid YAML: end of sequence flow not found");
}

TEST_F(LoaderTest, NotAMapping) {
  EXPECT_EQ(Error("- a\n- b\n"), "s.yaml:1: not a YAML mapping (got a list)");
  EXPECT_EQ(Error("# a comment\njust some text\n"), "s.yaml:2: not a YAML mapping (got a scalar)");
  EXPECT_EQ(Error("# nothing here\n"), "s.yaml: not a YAML mapping (the file is empty)");
  EXPECT_EQ(Error(std::string(kValid) + "---\nname: other\n"),
            "s.yaml:30: more than one YAML document");
}

TEST_F(LoaderTest, FileThatDoesNotExist) {
  const fs::path p = dir_ / "nope.yaml";
  const StatusOr<Scenario> r = LoadScenarioFile(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), p.string() + ": scenario file not found");
}

TEST_F(LoaderTest, UndefinedVehicleInCamera) {
  EXPECT_EQ(Error(Valid("vehicle: follower", "vehicle: folower")),
            "s.yaml:16: key 'cameras[0].vehicle': vehicle 'folower' is not defined "
            "(did you mean 'follower'?)");
}

TEST_F(LoaderTest, UndefinedCameraInEvent) {
  EXPECT_EQ(Error(Valid("camera: follower/nose", "camera: follower/tail")),
            "s.yaml:26: key 'events[0].camera': camera 'follower/tail' is not defined (cameras "
            "are named '<vehicle>/<camera>') (known: follower/nose)");
  EXPECT_EQ(Error(Valid("camera: follower/nose", "camera: follower/nsoe")),
            "s.yaml:26: key 'events[0].camera': camera 'follower/nsoe' is not defined (cameras "
            "are named '<vehicle>/<camera>') (did you mean 'follower/nose'?)");
}

TEST_F(LoaderTest, CameraReferenceWithNoCamerasDefined) {
  std::string text = Valid(
      "cameras:\n  - name: nose\n    vehicle: follower\n    fovy_deg: 60\n"
      "    rate_hz: 15\n    perception:\n      target: leader\n",
      "");
  Replace(text, "controllers:\n  - type: formation\n    vehicle: follower\n    camera: nose\n", "");
  EXPECT_EQ(Error(text),
            "s.yaml:15: key 'events[0].camera': camera 'follower/nose' is not defined (cameras "
            "are named '<vehicle>/<camera>') (none are defined)");
}

TEST_F(LoaderTest, UndefinedVehicleAndCameraInController) {
  EXPECT_EQ(
      Error(Valid("    vehicle: follower\n    camera: nose", "    vehicle: x\n    camera: nose")),
      "s.yaml:23: key 'controllers[0].vehicle': vehicle 'x' is not defined (known: leader, "
      "follower)");
  EXPECT_EQ(Error(Valid("    camera: nose\n", "    camera: tail\n")),
            "s.yaml:24: key 'controllers[0].camera': camera 'tail' is not defined on vehicle "
            "'follower' (known: nose)");
}

TEST_F(LoaderTest, DuplicateVehicleNames) {
  EXPECT_EQ(Error(Valid("name: follower", "name: leader")),
            "s.yaml:10: key 'vehicles[1].name': duplicate vehicle name 'leader' (first at line 6)");
}

TEST_F(LoaderTest, DuplicateCameraOnAVehicle) {
  EXPECT_EQ(Error(Valid("controllers:\n", "  - {name: nose, vehicle: follower}\ncontrollers:\n")),
            "s.yaml:21: key 'cameras[1].name': duplicate camera 'nose' on vehicle 'follower' "
            "(first at line 15)");
}

TEST_F(LoaderTest, UnknownMetric) {
  EXPECT_EQ(Error(Valid("metric: formation_error_rms", "metric: formation_eror_rms")),
            "s.yaml:28: key 'expectations[0].metric': unknown metric 'formation_eror_rms' "
            "(did you mean 'formation_error_rms'?)");
}

TEST_F(LoaderTest, ExpectationBounds) {
  EXPECT_EQ(Error(Valid("{metric: formation_error_rms, max: 1.5}", "{metric: time_lost_s}")),
            "s.yaml:28: key 'expectations[0]': an expectation needs min, max or both");
  EXPECT_EQ(Error(Valid("max: 1.5}", "min: 2, max: 1.5}")),
            "s.yaml:28: key 'expectations[0].min': min (2) must be <= max (1.5)");
}

TEST_F(LoaderTest, ControllerOnVehicleWithPath) {
  EXPECT_EQ(Error(Valid("    vehicle: follower\n    camera: nose",
                        "    vehicle: leader\n    camera: nose")),
            "s.yaml:23: key 'controllers[0].vehicle': vehicle 'leader' flies a path (vehicle at "
            "line 6); a vehicle with a controller must not also have one");
}

TEST_F(LoaderTest, SecondControllerOnAVehicle) {
  EXPECT_EQ(Error(Valid("events:\n", "  - {vehicle: follower, camera: nose}\nevents:\n")),
            "s.yaml:25: key 'controllers[1].vehicle': vehicle 'follower' already has a "
            "controller (at line 22)");
}

TEST_F(LoaderTest, ControllerCameraNeedsPerception) {
  std::string text = Valid("    perception:\n      target: leader\n", "");
  EXPECT_EQ(Error(text),
            "s.yaml:22: key 'controllers[0].camera': camera 'follower/nose' has no perception "
            "block");
}

TEST_F(LoaderTest, PerceptionTargetMustBeAnotherVehicle) {
  EXPECT_EQ(Error(Valid("target: leader", "target: follower")),
            "s.yaml:20: key 'cameras[0].perception.target': target must be a vehicle other than "
            "the camera's own ('follower')");
}

TEST_F(LoaderTest, InjectorChainIsReadInOrderWithItsOptions) {
  const StatusOr<Scenario> r = Load(Valid(
      "    rate_hz: 15\n",
      "    rate_hz: 15\n    injectors:\n      - {type: motion_blur, length: 7, angle_deg: 11}\n"
      "      - {type: gaussian_noise, variance: 0.02}\n      - {type: poisson_noise}\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  const auto& chain = r->cameras[0].injectors;
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(chain[0].type, "motion_blur");
  EXPECT_EQ(std::get<render::MotionBlurOptions>(chain[0].options).length, 7);
  EXPECT_EQ(std::get<render::MotionBlurOptions>(chain[0].options).angle_deg, 11);
  EXPECT_EQ(std::get<render::GaussianNoiseOptions>(chain[1].options).variance, 0.02);
  EXPECT_EQ(std::get<render::GaussianNoiseOptions>(chain[1].options).mean, 0.0);
  EXPECT_EQ(chain[2].type, "poisson_noise");
  EXPECT_TRUE(Load(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    injectors: []\n")).ok());
}

TEST_F(LoaderTest, BadInjectorsNameTheirKey) {
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: gausian_noise}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].type': unknown injector 'gausian_noise' (did "
            "you mean 'gaussian_noise'?)");
  EXPECT_EQ(
      Error(Valid("    rate_hz: 15\n",
                  "    rate_hz: 15\n    injectors: [{type: gaussian_noise, variance: -1}]\n")),
      "s.yaml:19: key 'cameras[0].injectors[0].variance': variance must be >= 0, got -1");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: poisson_noise, variance: 1}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].variance': unknown key 'variance' (known: "
            "type)");
}

// Every registered injector type loads with its defaults.
TEST_F(LoaderTest, EveryInjectorTypeLoadsWithDefaults) {
  const char* types[] = {"gaussian_noise",
                         "speckle_noise",
                         "poisson_noise",
                         "motion_blur",
                         "occlusion",
                         "dead_pixels",
                         "fixed_pattern_noise",
                         "frame_drop",
                         "frame_freeze",
                         "latency_jitter",
                         "defocus",
                         "lens_distortion",
                         "vignetting",
                         "gamma_exposure",
                         "illumination_change",
                         "jpeg"};
  for (const char* type : types) {
    SCOPED_TRACE(type);
    const StatusOr<Scenario> r =
        Load(Valid("    rate_hz: 15\n",
                   "    rate_hz: 15\n    injectors: [{type: " + std::string(type) + "}]\n"));
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->cameras[0].injectors.at(0).type, type);
  }
  for (const char* first : {"exposure_blur", "rolling_shutter"}) {
    SCOPED_TRACE(first);
    EXPECT_TRUE(Load(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    injectors: [{type: " +
                                                    std::string(first) + "}, {type: jpeg}]\n"))
                    .ok());
  }
}

TEST_F(LoaderTest, SubframeInjectorsMustComeFirst) {
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors:\n      - {type: gaussian_noise}\n"
                        "      - {type: exposure_blur, exposure_ms: 20}\n")),
            "s.yaml:21: key 'cameras[0].injectors[1]': exposure_blur must be the first injector "
            "of a chain: it re-renders the scene, which would discard the effects of "
            "'gaussian_noise' before it");
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: rolling_shutter}, "
                        "{type: exposure_blur}]\n"))
                .find("exposure_blur must be the first injector"),
            std::string::npos);
}

TEST_F(LoaderTest, InjectorOptionsAreRangeChecked) {
  EXPECT_EQ(
      Error(Valid("    rate_hz: 15\n",
                  "    rate_hz: 15\n    injectors: [{type: occlusion, fraction_max: 1.5}]\n")),
      "s.yaml:19: key 'cameras[0].injectors[0].fraction_max': fraction_max must be <= 1, "
      "got 1.5");
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: occlusion, "
                        "fraction_min: 0.6, fraction_max: 0.4}]\n"))
                .find("s.yaml:19: key 'cameras[0].injectors[0]': occlusion: fraction_max must be "
                      ">= fraction_min"),
            std::string::npos);
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: "
                        "exposure_blur, subframes: 1}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].subframes': subframes must be >= 2, got 1");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: "
                        "frame_drop, probabilty: 0.1}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].probabilty': unknown key 'probabilty' (did "
            "you mean 'probability'?)");
}

TEST_F(LoaderTest, LensDistortionMustNotFoldInsideTheImage) {
  EXPECT_TRUE(Load(Valid("    rate_hz: 15\n",
                         "    rate_hz: 15\n    injectors: [{type: lens_distortion, k1: -0.1}]\n"))
                  .ok());
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: lens_distortion, k1: -2}]\n"))
                .find("s.yaml:19: key 'cameras[0].injectors[0]': lens_distortion:"),
            std::string::npos);
}

TEST_F(LoaderTest, OcclusionTargetIsAnObjectTheCameraSees) {
  const StatusOr<Scenario> r = Load(
      Valid("    rate_hz: 15\n",
            "    rate_hz: 15\n    injectors: [{type: occlusion, target: leader, value: 90}]\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(std::get<render::OcclusionOptions>(r->cameras[0].injectors[0].options).target,
            "leader");
  EXPECT_EQ(std::get<render::OcclusionOptions>(r->cameras[0].injectors[0].options).value, 90);
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: occlusion, target: leder}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].target': occlusion target 'leder' is not a "
            "vehicle or actor this camera sees (did you mean 'leader'?)");
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: occlusion, target: follower}]\n"))
                .find("occlusion target 'follower' is not"),
            std::string::npos);
}

TEST_F(LoaderTest, InfraredCamerasGetQuarkDefaultsAndTheirOptions) {
  // A second, infrared camera beside the nose camera.
  const std::string thermal =
      "cameras:\n  - name: thermal\n    vehicle: follower\n    mode: ir\n"
      "    ir: {agc: fixed, range_min_k: 250, range_max_k: 350}\n";
  const StatusOr<Scenario> r = Load(Valid("cameras:\n", thermal));
  ASSERT_TRUE(r.ok()) << r.status().message();
  const CameraConfig& c = r->cameras[0];
  ASSERT_TRUE(c.ir.has_value());
  EXPECT_EQ(c.mount.width, 640);
  EXPECT_EQ(c.mount.height, 512);
  // 32 degrees horizontal on 640 x 512.
  const double hfov = 2 * std::atan(std::tan(c.mount.fovy_deg * M_PI / 360) * 640 / 512);
  EXPECT_NEAR(hfov * 180 / M_PI, 32.0, 1e-3);
  EXPECT_EQ(c.ir->agc, render::IrOptions::Agc::kFixed);
  EXPECT_EQ(c.ir->range_min_k, 250);
  EXPECT_EQ(c.ir->range_max_k, 350);
  EXPECT_FALSE(r->cameras[1].ir.has_value());

  EXPECT_EQ(Error(Valid("cameras:\n",
                        "cameras:\n  - name: thermal\n    vehicle: follower\n"
                        "    mode: ir\n    ir: {agc: log}\n")),
            "s.yaml:18: key 'cameras[0].ir.agc': unknown agc 'log' (known: linear, fixed)");
  EXPECT_EQ(Error(Valid("cameras:\n",
                        "cameras:\n  - name: thermal\n    vehicle: follower\n"
                        "    ir: {gain: 2}\n")),
            "s.yaml:17: key 'cameras[0].ir': ir options need mode: ir");
  EXPECT_NE(Error(Valid("cameras:\n",
                        "cameras:\n  - name: thermal\n    vehicle: follower\n"
                        "    mode: ir\n    ir: {range_min_k: 300, range_max_k: 280}\n"))
                .find("s.yaml:18: key 'cameras[0].ir': ir: range_max_k must be > range_min_k"),
            std::string::npos);
  EXPECT_EQ(Error(Valid("    fovy_deg: 60\n", "    fovy_deg: 60\n    mode: ir\n")),
            "s.yaml:20: key 'cameras[0].perception': perception pipeline color_blob needs a colour "
            "camera (mode: rgb)");
}

TEST_F(LoaderTest, EventTimesAndTypes) {
  EXPECT_EQ(Error(Valid("to: 12", "to: 31")),
            "s.yaml:26: key 'events[0].to': to must be <= 30, got 31");
  EXPECT_EQ(Error(Valid("to: 12", "to: 9")),
            "s.yaml:26: key 'events[0].to': to must be > from (10), got 9");
  EXPECT_EQ(Error(Valid("from: 10", "from: -1")),
            "s.yaml:26: key 'events[0].from': from must be >= 0, got -1");
  EXPECT_EQ(Error(Valid("type: camera_blackout", "type: camera_blackot")),
            "s.yaml:26: key 'events[0].type': unknown event type 'camera_blackot' "
            "(did you mean 'camera_blackout'?)");
  EXPECT_EQ(Error(Valid("camera: follower/nose", "vehicle: leader")),
            "s.yaml:26: key 'events[0].vehicle': unknown key 'vehicle' (known: type, camera, "
            "from, to)");
}

TEST_F(LoaderTest, PathChangeNeedsAPathFlownVehicle) {
  EXPECT_EQ(Error(Valid("  - {type: camera_blackout, camera: follower/nose, from: 10, to: 12}",
                        "  - {type: path_change, at: 5, vehicle: follower, path: "
                        "[{position: [0, 0, 10]}]}")),
            "s.yaml:26: key 'events[0].vehicle': vehicle 'follower' is flown by a controller; "
            "path_change needs a vehicle that flies a path");
}

TEST_F(LoaderTest, ActorPathTimes) {
  const std::string actor =
      "actors:\n  - name: box1\n    path:\n      - {t: 0, position: [0, 0, 1]}\n"
      "      - {t: 5, position: [1, 0, 1]}\n      - {t: 5, position: [2, 0, 1]}\n";
  EXPECT_EQ(Error(std::string(kValid) + actor),
            "s.yaml:34: key 'actors[0].path[2].t': t must be > the previous t (5), got 5");
  std::string late = actor;
  Replace(late, "t: 0", "t: 1");
  EXPECT_EQ(Error(std::string(kValid) + late),
            "s.yaml:32: key 'actors[0].path[0].t': the first t must be 0, got 1");
  std::string clash = actor;
  Replace(clash, "box1", "leader");
  EXPECT_EQ(Error(std::string(kValid) + clash),
            "s.yaml:30: key 'actors[0].name': name 'leader' is already used by a vehicle or actor");
}

TEST_F(LoaderTest, AirframesAndActorOrientationsLoad) {
  std::string text = Valid("    start: {position: [0, 0, 30]}\n",
                           "    start: {position: [0, 0, 30]}\n"
                           "    airframe: {class: cessna_like, size_m: 1.5}\n");
  text +=
      "actors:\n"
      "  - name: airliner\n"
      "    airframe: {class: airliner_twin}\n"
      "    rgb: [0.9, 0.1, 0.1]\n"
      "    path:\n"
      "      - {t: 0, position: [0, 100, 50], rpy_deg: [0, 0, 90]}\n"
      "      - {t: 10, position: [0, 200, 50], rpy_deg: [30, 5, 180]}\n";
  const StatusOr<Scenario> r = Load(text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->vehicles[0].airframe.has_value());
  EXPECT_EQ(r->vehicles[0].airframe->class_name, "cessna_like");
  EXPECT_DOUBLE_EQ(r->vehicles[0].airframe->size_m, 1.5);
  EXPECT_FALSE(r->vehicles[1].airframe.has_value());
  ASSERT_EQ(r->actors.size(), 1u);
  const sim::ActorSpec& a = r->actors[0];
  ASSERT_TRUE(a.airframe.has_value());
  EXPECT_EQ(a.airframe->class_name, "airliner_twin");
  EXPECT_DOUBLE_EQ(a.airframe->size_m, 0.0);  // native size
  EXPECT_EQ(a.rpy_deg, (std::vector<Vec3>{Vec3(0, 0, 90), Vec3(30, 5, 180)}));
}

TEST_F(LoaderTest, BadAirframesAndOrientationsAreNamed) {
  const std::string at_leader = "    start: {position: [0, 0, 30]}\n";
  auto leader_with = [&](const std::string& airframe) {
    return Valid(at_leader, at_leader + "    airframe: " + airframe + "\n");
  };
  EXPECT_EQ(Error(leader_with("{class: cesna_like}")),
            "s.yaml:8: key 'vehicles[0].airframe.class': unknown airframe class 'cesna_like' "
            "(did you mean 'cessna_like'?)");
  EXPECT_EQ(Error(leader_with("{class: cessna_like, size_m: -1}")),
            "s.yaml:8: key 'vehicles[0].airframe.size_m': size_m must be >= 0, got -1");
  EXPECT_EQ(Error(leader_with("{size_m: 2}")),
            "s.yaml:8: key 'vehicles[0].airframe.class': required key is missing");
  EXPECT_EQ(Error(leader_with("{class: cessna_like, scale: 2}")),
            "s.yaml:8: key 'vehicles[0].airframe.scale': unknown key 'scale' (known: class, "
            "size_m)");
  EXPECT_EQ(Error(Valid("  - name: leader\n", "  - name: world\n")),
            "s.yaml:6: key 'vehicles[0].name': name 'world' is reserved (world cameras are "
            "named 'world/<camera>')");
  const std::string actor =
      "actors:\n  - name: kite\n    airframe: {class: glider_ttail}\n    path:\n"
      "      - {t: 0, position: [0, 0, 10], rpy_deg: [0, 0, 0]}\n"
      "      - {t: 5, position: [1, 0, 10]}\n";
  EXPECT_EQ(Error(std::string(kValid) + actor),
            "s.yaml:34: key 'actors[0].path[1]': rpy_deg must be given for every path point or "
            "for none (the first point has one)");
  std::string late = actor;
  Replace(late, ", rpy_deg: [0, 0, 0]}", "}");
  Replace(late, "[1, 0, 10]}", "[1, 0, 10], rpy_deg: [0, 0, 0]}");
  EXPECT_EQ(Error(std::string(kValid) + late),
            "s.yaml:34: key 'actors[0].path[1].rpy_deg': rpy_deg must be given for every path "
            "point or for none (the first point has none)");
  std::string far = actor;
  Replace(far, "rpy_deg: [0, 0, 0]", "rpy_deg: [0, 0, 400]");
  EXPECT_EQ(Error(std::string(kValid) + far),
            "s.yaml:33: key 'actors[0].path[0].rpy_deg[2]': rpy_deg[2] must be <= 360, got 400");
  std::string shaped = actor;
  Replace(shaped, "    airframe:", "    shape: sphere\n    airframe:");
  EXPECT_EQ(Error(std::string(kValid) + shaped),
            "s.yaml:31: key 'actors[0].shape': shape does not apply to an actor with an airframe");
}

TEST_F(LoaderTest, ChoicesSuggestTheClosest) {
  EXPECT_EQ(Error(Valid("start: {position: [0, 0, 30]}",
                        "type: quadrotr\n    start: {position: [0, 0, 30]}")),
            "s.yaml:7: key 'vehicles[0].type': unknown vehicle type 'quadrotr' "
            "(did you mean 'quadrotor'?)");
}

TEST_F(LoaderTest, SeedsAreNonNegativeAndDistinct) {
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nseeds: [1, 2, 1]\n")),
            "s.yaml:3: key 'seeds[2]': seed 1 is listed twice");
  EXPECT_EQ(Error(Valid("duration: 30\n", "duration: 30\nseeds: []\n")),
            "s.yaml:3: key 'seeds': seeds must list at least one seed");
}

TEST_F(LoaderTest, OptionsValidateIsReportedAtItsBlock) {
  const std::string message = Error(Valid(
      "      target: leader\n", "      target: leader\n      detector: {h_min: 30, h_max: 10}\n"));
  const std::string prefix = "s.yaml:21: key 'cameras[0].perception.detector': ";
  EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_GT(message.size(), prefix.size());
}

TEST_F(LoaderTest, FirstErrorWins) {
  std::string text = Valid("duration: 30", "duration: -1");
  Replace(text, "fovy_deg: 60", "fovy_deg: 0");
  EXPECT_EQ(Error(text), "s.yaml:2: key 'duration': duration must be > 0, got -1");
}

}  // namespace
}  // namespace uavtb::scenarios
