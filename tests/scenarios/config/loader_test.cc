#include <gtest/gtest.h>

#include "loader_fixture.h"

namespace uavtb::scenarios {
namespace {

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
  EXPECT_EQ(m.size(), 17u);
  for (const char* name :
       {"formation_error_rms", "formation_error_max", "longest_lost_s", "time_lost_s",
        "time_tracked_fraction", "range_error_rms", "bearing_error_rms_deg",
        "final_formation_error", "turn_detection_delay_s", "landing_success",
        "touchdown_clearance_m", "time_to_decision_s", "time_to_touchdown_s", "landing_aborts",
        "landing_forced", "closest_person_m", "hover_parallax_px"}) {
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
  EXPECT_EQ(sizeof(perception::NoiseAdaptOptions), 5 * sizeof(double))  // bool + padding, 4 doubles
      << "NoiseAdaptOptions" << kHint;
  EXPECT_EQ(sizeof(perception::FigureGroundOptions),
            10 * sizeof(double))  // 9 doubles, int + padding
      << "FigureGroundOptions" << kHint;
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

}  // namespace
}  // namespace uavtb::scenarios
