// Timing injectors: frame drop rate, frame freeze lengths and held images,
// half-normal latency jitter.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <set>

#include "inject_sensor_test_util.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/timing.h"

namespace uavtb::render {
namespace {

TEST(FrameDropTest, DropRateMatchesTheProbability) {
  const double p = 0.3;
  const int n = 2000;
  Harness drop(CreateFrameDrop({.probability = p}));
  const Frame in = Flat(77, {16, 8});
  int dropped = 0;
  for (int i = 0; i < n; ++i) {
    const Frame out = drop.Apply(in);
    const bool lost = drop.Param("dropped") == 1;
    dropped += lost;
    EXPECT_EQ(out.valid, !lost);
    EXPECT_EQ(out.image.empty(), lost);
    if (!lost) {
      EXPECT_TRUE(SameImage(out.image, in.image));
    }
  }
  EXPECT_NEAR(dropped, n * p, 4 * std::sqrt(n * p * (1 - p)));
  Harness never(CreateFrameDrop({.probability = 0})), always(CreateFrameDrop({.probability = 1}));
  EXPECT_TRUE(never.Apply(in).valid);
  EXPECT_FALSE(always.Apply(in).valid);
}

// Frame i shows i in its first two pixels, so every frame is distinct.
Frame Numbered(int i) {
  Frame f = Flat(0, {8, 6}, CV_8UC1);
  f.stamp = i;
  f.image.at<uchar>(0, 0) = static_cast<uchar>(i % 256);
  f.image.at<uchar>(0, 1) = static_cast<uchar>(i / 256);
  return f;
}

TEST(FrameFreezeTest, RepeatsThePreFreezeImageForTheDrawnFramesThenResumes) {
  Harness freeze(CreateFrameFreeze({.probability = 0.2, .max_frames = 4}));
  int held = -1, left = 0;
  std::set<int> lengths;
  for (int i = 0; i < 600; ++i) {
    const Frame out = freeze.Apply(Numbered(i));
    const bool frozen = freeze.Param("frozen") == 1;
    const int frames_left = static_cast<int>(freeze.Param("frames_left"));
    EXPECT_EQ(out.stamp, i);
    if (left > 0) {  // inside a freeze: it must go on, one frame less
      ASSERT_TRUE(frozen) << i;
      EXPECT_EQ(frames_left, left - 1);
    } else if (frozen) {  // a freeze starts
      ASSERT_GE(held, 0) << "the first frame has nothing to repeat";
      lengths.insert(frames_left + 1);
    }
    if (frozen) {
      EXPECT_TRUE(SameImage(out.image, Numbered(held).image)) << i;
    } else {
      EXPECT_EQ(frames_left, 0);
      EXPECT_TRUE(SameImage(out.image, Numbered(i).image)) << i;
      held = i;
    }
    left = frames_left;
  }
  EXPECT_EQ(lengths, (std::set<int>{1, 2, 3, 4}));
}

TEST(LatencyJitterTest, DelaysAreHalfNormalAndAddToTheFrameDelay) {
  const double sigma_ms = 5;
  Harness jitter(CreateLatencyJitter({.sigma_ms = sigma_ms}));
  Frame in = Flat(0, {4, 4});
  in.delay = 1000;
  const int n = 20000;
  double sum_ms = 0;
  for (int i = 0; i < n; ++i) {
    const Frame out = jitter.Apply(in);
    const double delay_ms = jitter.Param("delay_ms");
    EXPECT_GE(delay_ms, 0);
    EXPECT_EQ(out.delay, in.delay + FromMs(delay_ms));
    EXPECT_NEAR(delay_ms * 1000, std::round(delay_ms * 1000), 1e-6);  // whole microseconds
    sum_ms += delay_ms;
  }
  const double half_normal_mean = sigma_ms * std::sqrt(2 / std::numbers::pi);
  EXPECT_NEAR(sum_ms / n, half_normal_mean, 0.05 * half_normal_mean);
  Harness none(CreateLatencyJitter({.sigma_ms = 0}));
  EXPECT_EQ(none.Apply(in).delay, in.delay);
}

}  // namespace
}  // namespace uavtb::render
