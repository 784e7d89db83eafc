// turn_detection_delay_s: the time from the leader's yaw first differing by
// 6 degrees from its value before a turn to the follower's estimate doing so.
#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/core/frames.h"
#include "uavtb/scenarios/run/metrics.h"

namespace uavtb::scenarios {
namespace {

// Yaw (rad) of a leader steady at 170 deg, turning left at 8 deg/s from
// 10 s to 15 s (through 180) and back right from 20 s to 25 s.
double Yaw(double t) {
  const double left = std::clamp(t - 10, 0.0, 5.0), right = std::clamp(t - 20, 0.0, 5.0);
  return WrapAngle(DegToRad(170.0 + 8.0 * (left - right)));
}

double DelayOf(const MetricsAccumulator& m) {
  for (const MetricValue& v : m.Finish()) {
    if (v.name == "turn_detection_delay_s") return v.value;
  }
  return -1.0;
}

TEST(TurnMetricTest, DelayIsTheEstimateLagAtTheSixDegreeCrossing) {
  MetricsAccumulator m(5.0);
  for (int k = 0; k <= 50 * 40; ++k) {  // 40 s at 50 Hz, the estimate 0.3 s late
    const double t = k / 50.0;
    m.AddHeading(t, Yaw(t), Yaw(t - 0.3), true);
  }
  // Both turns: 0.3 s, to a 20 ms sample.
  EXPECT_NEAR(DelayOf(m), 0.3, 0.03);
}

TEST(TurnMetricTest, AnUnseenTurnCountsItsWholeDurationAndNoTurnIsNaN) {
  MetricsAccumulator frozen(0), steady(0);
  for (int k = 0; k <= 50 * 19; ++k) {
    const double t = k / 50.0;
    frozen.AddHeading(t, Yaw(t), Yaw(0), true);
    steady.AddHeading(t, 0.0, 0.0, true);
  }
  // The yaw passes 6 deg at 10.75 s and has stayed within 2 deg for 2 s
  // from 16.75 s: the whole 6.0 s counts.
  EXPECT_NEAR(DelayOf(frozen), 6.0, 0.03);
  EXPECT_TRUE(std::isnan(DelayOf(steady)));
}

TEST(TurnMetricTest, ALeaderWanderingADegreeEachWayStillHasItsTurnMeasured) {
  // +-0.8 deg at 0.7 Hz on the straight legs (a nose along a noisy course):
  // the band of 2 deg arms the detector before the turn.
  MetricsAccumulator m(0);
  for (int k = 0; k <= 50 * 19; ++k) {
    const double t = k / 50.0;
    const double wobble = DegToRad(0.8) * std::sin(2 * 3.14159265358979 * 0.7 * t);
    m.AddHeading(t, WrapAngle(Yaw(t) + wobble), Yaw(t - 0.5), true);
  }
  EXPECT_NEAR(DelayOf(m), 0.5, 0.15);
}

TEST(TurnMetricTest, FollowersWhoseLeaderNeverTurnedLeaveTheDelayToTheOthers) {
  std::vector<MetricsAccumulator> followers(3, MetricsAccumulator(0));
  for (int k = 0; k <= 50 * 40; ++k) {
    const double t = k / 50.0;
    followers[0].AddHeading(t, 0.0, 0.0, true);
    followers[1].AddHeading(t, Yaw(t), Yaw(t - 0.4), true);
    followers[2].AddHeading(t, Yaw(t), Yaw(t - 0.2), true);
  }
  for (const MetricValue& v : WorstOf(followers)) {
    if (v.name == "turn_detection_delay_s") {
      EXPECT_NEAR(v.value, 0.4, 0.03);
    }
  }
}

}  // namespace
}  // namespace uavtb::scenarios
