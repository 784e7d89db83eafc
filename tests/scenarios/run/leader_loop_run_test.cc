// Closed-loop runs of the leader_moments scenarios, shortened: the camera
// keeps the formation through a turn (and notices the turn in time), while
// the radio alone, fading for 1 s every 8 s and then lost, does not; camera
// and radio together keep it after the loss.
#include <gtest/gtest.h>

#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(UAVTB_SOURCE_DIR) / "scenarios";

RunResult RunToEnd(const Scenario& s) {
  RunOptions options;
  options.write_outputs = false;
  const int warnings_before = sim::MujocoWarningCount();
  auto r = RunScenario(s, options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(sim::MujocoWarningCount(), warnings_before) << "MuJoCo warned during the run";
  return r.ok() ? r.value() : RunResult{};
}

Scenario Load(const std::string& file, double duration_s) {
  auto s = LoadScenarioFile(kScenarios / file);
  EXPECT_TRUE(s.ok()) << s.status().message();
  Scenario out = s.value();
  out.duration_s = duration_s;
  return out;
}

TEST(LeaderLoopRunTest, CameraHoldsTheFormationThroughATurnAndSeesItInTime) {
  // The first 35 s: the straight leg and the 45 degree left turn.
  const RunResult r = RunToEnd(Load("leader_moments.yaml", 35));
  EXPECT_LE(*r.Metric("formation_error_rms"), 1.0);
  EXPECT_LE(*r.Metric("formation_error_max"), 2.0);
  EXPECT_LE(*r.Metric("turn_detection_delay_s"), 1.0);
  EXPECT_LE(*r.Metric("longest_lost_s"), 0.5);
}

TEST(LeaderLoopRunTest, RadioAloneLosesTheFormationCameraAndRadioKeepIt) {
  const RunResult radio = RunToEnd(Load("leader_radio_radio.yaml", 60));
  EXPECT_GT(*radio.Metric("formation_error_max"), 2.0);
  // Both, shortened: the loss at 45 s moved to 25 s.
  Scenario both = Load("leader_radio_both.yaml", 40);
  for (EventConfig& e : both.events) {
    if (e.type == EventConfig::Type::kRadioLoss) {
      e.from_s = 25;
      e.to_s = 40;
    }
  }
  const RunResult r = RunToEnd(both);
  EXPECT_LE(*r.Metric("formation_error_max"), 2.0);
  EXPECT_LE(*r.Metric("longest_lost_s"), 0.5);
}

TEST(LeaderLoopRunTest, Dm642KernelsKeepTheFloatFormationAndABusyBoardDropsFrames) {
  // The first 20 s of leader_moments, same seed, float and fixed kernels,
  // both with exact navigation: the comparison is of the arithmetic. (With
  // the default GNSS/INS the two runs part within seconds, as any two
  // slightly different pipelines do on noisy states: 20 s give 0.45 against
  // 0.52 m, the 80 s scenarios docs/scenarios.md's table.)
  Scenario float_run = Load("leader_moments.yaml", 20);
  Scenario fixed_run = Load("leader_moments_dm642.yaml", 20);
  for (Scenario* s : {&float_run, &fixed_run}) {
    s->navigation.model = sim::NavigationOptions::Model::kTruth;
  }
  const RunResult flt = RunToEnd(float_run);
  const RunResult fixed = RunToEnd(fixed_run);
  const double rms_float = *flt.Metric("formation_error_rms");
  const double rms_fixed = *fixed.Metric("formation_error_rms");
  EXPECT_NEAR(rms_fixed, rms_float, 0.1 * rms_float);
  EXPECT_LE(*fixed.Metric("longest_lost_s"), 0.5);
  // The paper's 67.3 ms a frame against a 15 Hz camera (66 ms): every other
  // frame reaches a busy board and is dropped.
  const RunResult paper = RunToEnd(Load("leader_moments_dm642_paper_rate.yaml", 10));
  ASSERT_EQ(paper.cameras.size(), 1u);
  const RunResult::CameraRun& cam = paper.cameras[0];
  EXPECT_NEAR(cam.modelled_ms_median, 67.3, 0.5);
  EXPECT_NEAR(static_cast<double>(cam.processed) / cam.frames, 0.5, 0.01);
  EXPECT_EQ(cam.processed + cam.dropped_busy, cam.frames);
  EXPECT_LE(*paper.Metric("longest_lost_s"), 0.5);
  // Without the extra time the model's own frame (about 5 ms) drops nothing.
  Scenario model_only = Load("leader_moments_dm642_paper_rate.yaml", 3);
  model_only.cameras[0].perception->leader_moments.dm642_model.extra_ms = 0;
  const RunResult fast = RunToEnd(model_only);
  EXPECT_EQ(fast.cameras[0].dropped_busy, 0);
  EXPECT_GT(fast.cameras[0].modelled_ms_median, 3.0);
  EXPECT_LT(fast.cameras[0].modelled_ms_median, 8.0);
}

}  // namespace
}  // namespace uavtb::scenarios
