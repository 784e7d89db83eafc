#include "uavtb/scenarios/run/scheduler.h"

#include <gtest/gtest.h>

namespace uavtb::scenarios {
namespace {

TEST(SchedulerTest, RoundsPeriodsToPhysicsStep) {
  const RoundedPeriod cam = RoundPeriod(15.0, 2000);
  EXPECT_EQ(cam.period, 66000);  // 66.67 ms -> 33 steps of 2 ms
  EXPECT_NEAR(cam.actual_hz, 15.1515, 1e-3);
  EXPECT_EQ(RoundPeriod(50.0, 2000).period, 20000);
  EXPECT_EQ(RoundPeriod(5000.0, 2000).period, 2000);  // never below one step
  EXPECT_EQ(RoundLatency(30.0, 2000), 30000);
  EXPECT_EQ(RoundLatency(67.3, 2000), 68000);
  EXPECT_EQ(RoundLatency(0.0, 2000), 0);
}

TEST(SchedulerTest, StagesFireAtTheirRates) {
  Scheduler s(2000);
  const int cam = s.Add("camera", RoundPeriod(15.0, 2000).period);
  const int ctl = s.Add("controller", RoundPeriod(50.0, 2000).period);
  int cam_count = 0, ctl_count = 0;
  for (Tick t = 0; t < 10 * kTicksPerSecond; t += s.physics_step()) {
    cam_count += s.Due(cam, t);
    ctl_count += s.Due(ctl, t);
  }
  EXPECT_EQ(ctl_count, 500);
  EXPECT_EQ(cam_count, 152);  // ceil(10 s / 66 ms)
  EXPECT_EQ(s.name(cam), "camera");
}

TEST(DelayLineTest, ValueVisibleExactlyAfterLatencyAndHeld) {
  DelayLine<int> line;
  const Tick latency = 30000;
  Scheduler s(2000);
  const int cam = s.Add("camera", 66000);
  std::vector<std::pair<Tick, int>> seen;  // (first tick a value was visible, value)
  int frame = 0;
  for (Tick t = 0; t <= 300000; t += 2000) {
    if (s.Due(cam, t)) line.Push(t + latency, frame++);
    const int* v = line.Latest(t);
    if (v && (seen.empty() || seen.back().second != *v)) seen.emplace_back(t, *v);
    if (t < latency) {
      EXPECT_EQ(v, nullptr);
    }
  }
  ASSERT_EQ(seen.size(), 5u);
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].first, static_cast<Tick>(i) * 66000 + latency);
    EXPECT_EQ(seen[i].second, static_cast<int>(i));
  }
}

TEST(DelayLineTest, LatencyLongerThanPeriodKeepsOrder) {
  DelayLine<int> line;
  line.Push(100, 1);
  line.Push(150, 2);
  EXPECT_EQ(line.Latest(99), nullptr);
  EXPECT_EQ(*line.Latest(120), 1);
  EXPECT_EQ(*line.Latest(150), 2);
  EXPECT_EQ(*line.Latest(1000), 2);  // zero-order hold
}

}  // namespace
}  // namespace uavtb::scenarios
