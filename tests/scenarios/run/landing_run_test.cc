// The landing-spot pipeline and the landing controller in the closed loop
// (scenarios/landing_rgb_day.yaml, seed 1, cut to the 65 s the landing takes): the
// vehicle touches down clear of the people and structures, from its camera
// alone; a blind camera never lands it.
#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(UAVTB_SOURCE_DIR) / "scenarios";

Scenario Landing() {
  auto s = LoadScenarioFile(kScenarios / "landing_rgb_day.yaml");
  EXPECT_TRUE(s.ok()) << s.status().message();
  Scenario out = s.value();
  out.duration_s = 65;
  return out;
}

RunResult RunLanding(const Scenario& s) {
  RunOptions options;
  options.write_outputs = false;
  const int warnings_before = sim::MujocoWarningCount();
  auto r = RunScenario(s, options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(sim::MujocoWarningCount(), warnings_before);
  return r.value();
}

TEST(LandingRunTest, TouchesDownClearOfPeopleAndStructureFromItsCamera) {
  const RunResult r = RunLanding(Landing());
  EXPECT_EQ(*r.Metric("landing_success"), 1.0);
  EXPECT_GE(*r.Metric("touchdown_clearance_m"), 2.0);
  EXPECT_LE(*r.Metric("time_to_decision_s"), 8.0);
  EXPECT_LT(*r.Metric("time_to_touchdown_s"), 65.0);
  EXPECT_EQ(*r.Metric("landing_forced"), 0.0);
  // The hover's wander shows a 3 m structure at least 1 px of parallax over
  // 1/alpha frames (the evidence structure needs), and the closest person
  // below 10 m is measured.
  EXPECT_GE(*r.Metric("hover_parallax_px"), 1.0);
  EXPECT_GE(*r.Metric("closest_person_m"), 1.0);
  // Formation metrics belong to formation controllers: none here.
  EXPECT_FALSE(r.Metric("formation_error_rms").has_value());
}

TEST(LandingRunTest, ABlindCameraNeverLands) {
  // The camera is black throughout: nothing can be registered, no spot is
  // reported, the controller never commits and the vehicle never touches
  // down (within the run, before any forced descent).
  Scenario s = Landing();
  s.duration_s = 15;
  EventConfig blackout;
  blackout.type = EventConfig::Type::kCameraBlackout;
  blackout.camera = "uav/belly";
  blackout.from_s = 0;
  blackout.to_s = 15;
  s.events.push_back(blackout);
  const RunResult r = RunLanding(s);
  EXPECT_EQ(*r.Metric("landing_success"), 0.0);
  EXPECT_TRUE(std::isnan(*r.Metric("time_to_decision_s")));
  EXPECT_TRUE(std::isnan(*r.Metric("time_to_touchdown_s")));
}

}  // namespace
}  // namespace uavtb::scenarios
