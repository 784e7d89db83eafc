#include "uavtb/scenarios/run/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavtb::scenarios {
namespace {

double Get(const std::vector<MetricValue>& m, const std::string& name) {
  for (const auto& v : m) {
    if (v.name == name) return v.value;
  }
  ADD_FAILURE() << "no metric " << name;
  return 0;
}

TEST(MetricsTest, FormationErrorAfterSettlingOnly) {
  MetricsAccumulator a(5.0);
  a.AddFormation(1.0, 100.0);  // settling: excluded
  a.AddFormation(6.0, 3.0);
  a.AddFormation(7.0, 4.0);
  const auto m = a.Finish();
  EXPECT_NEAR(Get(m, "formation_error_rms"), std::sqrt((9.0 + 16.0) / 2), 1e-12);
  EXPECT_EQ(Get(m, "formation_error_max"), 4.0);
  EXPECT_EQ(Get(m, "final_formation_error"), 4.0);
}

TEST(MetricsTest, LongestLostIsTheLongestContinuousRun) {
  MetricsAccumulator a(0);
  using perception::TrackState;
  for (int i = 0; i < 10; ++i) a.AddTrackState(TrackState::kLost, 0.1);
  a.AddTrackState(TrackState::kTracked, 0.1);
  for (int i = 0; i < 3; ++i) a.AddTrackState(TrackState::kLost, 0.1);
  a.AddTrackState(TrackState::kCoasting, 0.1);
  const auto m = a.Finish();
  EXPECT_NEAR(Get(m, "longest_lost_s"), 1.0, 1e-9);
  EXPECT_NEAR(Get(m, "time_lost_s"), 1.3, 1e-9);
  EXPECT_NEAR(Get(m, "time_tracked_fraction"), 0.1 / 1.5, 1e-9);
}

TEST(MetricsTest, WorstFollowerDecidesAndOneFollowersLossIsNotHiddenByAnother) {
  using perception::TrackState;
  MetricsAccumulator lost(0), tracked(0);
  for (int i = 0; i < 100; ++i) {
    lost.AddTrackState(TrackState::kLost, 0.1);
    tracked.AddTrackState(TrackState::kTracked, 0.1);
    lost.AddFormation(i * 0.1, 1.0);
    tracked.AddFormation(i * 0.1, 2.0);
  }
  lost.AddRange(20, 20);
  tracked.AddRange(21, 20);
  lost.AddBearing(0);
  tracked.AddBearing(1);
  const auto m = WorstOf({lost, tracked});
  EXPECT_NEAR(Get(m, "longest_lost_s"), 10.0, 1e-9);
  EXPECT_EQ(Get(m, "time_tracked_fraction"), 0.0);
  EXPECT_EQ(Get(m, "formation_error_max"), 2.0);
  EXPECT_EQ(Get(m, "range_error_rms"), 1.0);
}

TEST(MetricsTest, MetricWithoutSamplesIsNanAndFailsItsExpectation) {
  MetricsAccumulator never_detected(0);
  never_detected.AddFormation(1.0, 0.5);
  const auto m = WorstOf({never_detected});
  EXPECT_TRUE(std::isnan(Get(m, "range_error_rms")));
  ExpectationConfig e;
  e.metric = "range_error_rms";
  e.max = 1.0;
  ExpectationConfig known;
  known.metric = "formation_error_max";
  known.max = 1.0;
  ExpectationConfig missing;
  missing.metric = "no_such_metric";
  missing.min = 0.0;
  const auto r = CheckExpectations({e, known, missing}, m);
  EXPECT_FALSE(r[0].pass);
  EXPECT_TRUE(r[1].pass);
  EXPECT_FALSE(r[2].pass);
}

}  // namespace
}  // namespace uavtb::scenarios
