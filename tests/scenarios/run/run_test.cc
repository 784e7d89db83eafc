// Closed-loop scenario tests: the loop holds formation from pixels alone, a
// camera blackout loses the track (so nothing leaks from ground truth), and a
// run is byte-for-byte reproducible from its seed.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(UAVTB_SOURCE_DIR) / "scenarios";

Scenario Load(const std::string& file) {
  auto s = LoadScenarioFile(kScenarios / file);
  EXPECT_TRUE(s.ok()) << s.status().message();
  return s.value();
}

RunResult RunToEnd(const Scenario& s, RunOptions options = {}) {
  if (options.out_dir.empty()) options.write_outputs = false;
  const int warnings_before = sim::MujocoWarningCount();
  auto r = RunScenario(s, options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(sim::MujocoWarningCount(), warnings_before) << "MuJoCo warned during the run";
  return r.value();
}

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ScenarioRunTest, DefaultScenarioHoldsFormationFromPixels) {
  const RunResult r = RunToEnd(Load("leader_follower.yaml"));
  EXPECT_TRUE(r.passed);
  EXPECT_LE(*r.Metric("formation_error_rms"), 1.5);
  EXPECT_LE(*r.Metric("formation_error_max"), 4.0);
  EXPECT_LE(*r.Metric("longest_lost_s"), 0.5);
  EXPECT_GT(*r.Metric("time_tracked_fraction"), 0.9);
}

TEST(ScenarioRunTest, BlackoutLosesTrackAndFormationWhileControlStaysBlind) {
  Scenario blackout = Load("leader_follower_blackout.yaml");
  blackout.duration_s = 40;
  Scenario clear = blackout;
  clear.events.clear();

  const RunResult with = RunToEnd(blackout);
  const RunResult without = RunToEnd(clear);
  // Without the blackout the same scenario holds formation ...
  EXPECT_LE(*without.Metric("formation_error_max"), 4.0);
  EXPECT_LE(*without.Metric("longest_lost_s"), 0.5);
  // ... with it the track is declared lost and the follower leaves the bound.
  EXPECT_GE(*with.Metric("longest_lost_s"), 3.0);
  EXPECT_GT(*with.Metric("formation_error_max"), 4.0);
}

TEST(ScenarioRunTest, FasterLeaderWithPathChangeStaysInFormation) {
  const RunResult r = RunToEnd(Load("leader_follower_fast.yaml"));
  EXPECT_TRUE(r.passed);
  EXPECT_LE(*r.Metric("formation_error_max"), 4.0);
}

TEST(ScenarioRunTest, HiddenLeaderIsLostThenReacquired) {
  Scenario s = Load("leader_follower.yaml");
  s.duration_s = 20;
  EventConfig loss;
  loss.type = EventConfig::Type::kLeaderLoss;
  loss.vehicle = "leader";
  loss.from_s = 8;
  loss.to_s = 12;
  s.events.push_back(loss);
  const RunResult r = RunToEnd(s);
  // 4 s hidden: coasting for coast_s (1 s), then lost until it reappears.
  EXPECT_GE(*r.Metric("longest_lost_s"), 2.5);
  EXPECT_LE(*r.Metric("longest_lost_s"), 4.0);
  // After it reappears the follower finds it again: the last seconds are tracked.
  EXPECT_LT(*r.Metric("time_lost_s"), 5.0);
  EXPECT_GT(*r.Metric("time_tracked_fraction"), 0.6);
}

TEST(ScenarioRunTest, SameSeedGivesByteIdenticalOutputsAndAnotherSeedDiffers) {
  Scenario s = Load("leader_follower.yaml");
  s.duration_s = 8;
  // With an injector chain, so the noise streams are covered too.
  InjectorConfig blur, noise;
  blur.type = "motion_blur";
  blur.options = render::MotionBlurOptions{3, 10};
  noise.type = "gaussian_noise";
  noise.options = render::GaussianNoiseOptions{0, 0.0005};
  s.cameras[0].injectors = {blur, noise};
  const auto base = std::filesystem::temp_directory_path() / "uavtb_determinism_test";
  std::filesystem::remove_all(base);
  RunOptions o;
  o.video = false;
  o.plots = false;
  o.out_dir = base / "a";
  RunToEnd(s, o);
  o.out_dir = base / "b";
  RunToEnd(s, o);
  o.out_dir = base / "c";
  o.seed = s.seed + 1;
  RunToEnd(s, o);
  for (const char* f : {"report.json", "timeseries.csv", "injections.jsonl"}) {
    const std::string a = ReadFile(base / "a" / f), b = ReadFile(base / "b" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f << " differs between two runs with the same seed";
  }
  // The noise (and the wind) differ with the seed; the chain's fixed options do not.
  for (const char* f : {"report.json", "timeseries.csv"}) {
    EXPECT_NE(ReadFile(base / "a" / f), ReadFile(base / "c" / f))
        << f << " is the same for another seed";
  }
  std::filesystem::remove_all(base);
}

// Every injector at once (the nose camera's chain and the thermal camera's),
// twice with the same seed: byte-identical frames (the video), labels
// (injections.jsonl), time series and report.
TEST(ScenarioRunTest, AllInjectorsAreDeterministic) {
  std::string text = ReadFile(kScenarios / "leader_follower_ir.yaml");
  const std::string nose_rate = "    rate_hz: 15\n    perception:";
  ASSERT_NE(text.find(nose_rate), std::string::npos);
  text.replace(text.find(nose_rate), nose_rate.size(),
               "    rate_hz: 15\n"
               "    injectors:\n"
               "      - {type: exposure_blur, exposure_ms: 8, subframes: 3}\n"
               "      - {type: lens_distortion, k1: -0.05, p1: 0.001}\n"
               "      - {type: defocus, radius: 1}\n"
               "      - {type: vignetting, strength: 0.3}\n"
               "      - {type: gamma_exposure, gain: 1.1, gamma: 0.9}\n"
               "      - {type: illumination_change, rate: 0.2, step_probability: 0.2}\n"
               "      - {type: motion_blur, length: 3, angle_deg: 20}\n"
               "      - {type: gaussian_noise, variance: 0.0005}\n"
               "      - {type: speckle_noise, variance: 0.002}\n"
               "      - {type: poisson_noise}\n"
               "      - {type: fixed_pattern_noise}\n"
               "      - {type: dead_pixels, fraction: 0.001, hot_fraction: 0.001}\n"
               "      - {type: occlusion, fraction_min: 0.1, fraction_max: 0.3, target: leader}\n"
               "      - {type: jpeg, quality: 70}\n"
               "      - {type: frame_freeze, probability: 0.2, max_frames: 2}\n"
               "      - {type: latency_jitter, sigma_ms: 10}\n"
               "      - {type: frame_drop, probability: 0.2}\n"
               "    perception:");
  const std::string thermal_chain = "    injectors:\n      - {type: fixed_pattern_noise";
  ASSERT_NE(text.find(thermal_chain), std::string::npos);
  text.replace(text.find(thermal_chain), thermal_chain.size(),
               "    injectors:\n      - {type: rolling_shutter, readout_ms: 20, bands: 4}\n"
               "      - {type: fixed_pattern_noise");
  auto loaded = LoadScenarioText(text, "all_injectors.yaml", kScenarios);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  Scenario s = loaded.value();
  s.duration_s = 3;
  s.metrics_after_s = 1;
  s.output.video_camera = "follower/nose";
  const auto base = std::filesystem::temp_directory_path() / "uavtb_all_injectors_test";
  std::filesystem::remove_all(base);
  RunOptions o;
  o.plots = false;
  o.out_dir = base / "a";
  RunToEnd(s, o);
  o.out_dir = base / "b";
  RunToEnd(s, o);
  const std::string injections = ReadFile(base / "a" / "injections.jsonl");
  for (const char* type :
       {"exposure_blur", "rolling_shutter", "lens_distortion", "defocus", "vignetting",
        "gamma_exposure", "illumination_change", "motion_blur", "gaussian_noise", "speckle_noise",
        "poisson_noise", "fixed_pattern_noise", "dead_pixels", "occlusion", "jpeg", "frame_freeze",
        "latency_jitter", "frame_drop"}) {
    EXPECT_NE(injections.find(std::string("\"injector\":\"") + type + "\""), std::string::npos)
        << type << " never applied";
  }
  EXPECT_NE(injections.find("\"dropped\":1.0"), std::string::npos) << "no frame was dropped";
  for (const char* f : {"report.json", "timeseries.csv", "injections.jsonl", "follower_nose.avi"}) {
    const std::string a = ReadFile(base / "a" / f), b = ReadFile(base / "b" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between two runs with the same seed";
  }
  std::filesystem::remove_all(base);
}

// A second camera whose chain re-renders sub-frames (and so steps the physics
// ahead and back) leaves the flight bit-identical.
TEST(ScenarioRunTest, SubframeLookAheadLeavesTheFlightUnchanged) {
  Scenario plain = Load("leader_follower.yaml");
  plain.duration_s = 6;
  plain.metrics_after_s = 1;
  Scenario with = plain;
  CameraConfig side = with.cameras[0];
  side.name = "side";
  side.mount.name = "side";
  side.perception.reset();
  side.rate_hz = 10;
  InjectorConfig exposure;
  exposure.type = "exposure_blur";
  exposure.options = render::ExposureBlurOptions{.exposure_ms = 20, .subframes = 3};
  side.injectors = {exposure};
  with.cameras.push_back(side);
  const auto base = std::filesystem::temp_directory_path() / "uavtb_lookahead_test";
  std::filesystem::remove_all(base);
  RunOptions o;
  o.video = false;
  o.plots = false;
  o.out_dir = base / "plain";
  RunToEnd(plain, o);
  o.out_dir = base / "with";
  RunToEnd(with, o);
  const std::string a = ReadFile(base / "plain" / "timeseries.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == ReadFile(base / "with" / "timeseries.csv"));
  EXPECT_NE(ReadFile(base / "with" / "injections.jsonl").find("\"span_ms\":20.0"),
            std::string::npos);
  std::filesystem::remove_all(base);
}

// The navigation seam: every vehicle sees itself through its navigation
// estimate. A 20 m constant horizontal position error of both vehicles
// (vertical ones could fly them into the ground) moves the
// leader's flown path (its autopilot flies by the estimate) but not the
// camera-only formation (the follower measures the leader relative to
// itself and subtracts its own estimate): the bias only cancels if the
// pipeline and the controller use the same estimate, not the simulator's
// truth.
TEST(ScenarioRunTest, VehiclesFlyByTheirNavigationEstimate) {
  Scenario exact = Load("leader_follower_short.yaml");
  exact.navigation.model = sim::NavigationOptions::Model::kTruth;
  Scenario biased = exact;
  sim::NavigationOptions bias;
  bias.position_bias_sigma_m = 20;
  bias.vertical_bias_sigma_m = 0;
  bias.position_bias_tau_s = 1e9;  // constant over the run
  bias.position_sigma_m = bias.vertical_sigma_m = bias.velocity_sigma = 0;
  bias.attitude_sigma_deg = bias.attitude_bias_sigma_deg = bias.heading_bias_sigma_deg = 0;
  bias.rate_sigma_deg_s = 0;
  biased.navigation = bias;
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / "uavtb_nav_seam_test";
  o.video = o.plots = false;
  const RunResult a = RunToEnd(exact, o);
  o.out_dir += "_biased";
  const RunResult b = RunToEnd(biased, o);
  // A leak would leave the follower off by the difference of the two
  // vehicles' 20 m errors; the formation is as good as with exact states
  // (0.49 against 0.66 m: the leader flies another path).
  EXPECT_LE(*b.Metric("formation_error_rms"), 1.0);
  EXPECT_LE(*b.Metric("formation_error_max"), 4.0);
  EXPECT_LE(*b.Metric("longest_lost_s"), 0.5);
  // The leader flies its path from where it believes it is: with the same
  // seed and wind, only its navigation error can move its true end point
  // (2.6 m after 15 s here; with the autopilot on the true state, 0).
  const auto last_row = [](const std::filesystem::path& dir) {
    const std::string csv = ReadFile(dir / "timeseries.csv");
    const std::string line = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
    return Vec3(v[1], v[2], v[3]);  // t, leader_x, leader_y, leader_z
  };
  EXPECT_GT((last_row(o.out_dir) - last_row(a.out_dir)).norm(), 1.0);
}

}  // namespace
}  // namespace uavtb::scenarios
