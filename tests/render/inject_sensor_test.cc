// Dead pixels and fixed pattern noise (patterns that stay put, their counts
// and statistics), and the six sensor, occlusion and timing injectors
// together: determinism, grey and dropped frames, option validation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "inject_sensor_test_util.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/occlusion.h"
#include "uavtb/render/inject/sensor.h"
#include "uavtb/render/inject/timing.h"

namespace uavtb::render {
namespace {

TEST(DeadPixelsTest, CountsFollowTheRoundingRuleAndPixelsStayForTheRun) {
  Harness dead(CreateDeadPixels({.fraction = 0.01, .hot_fraction = 0.005}));
  const cv::Size size(640, 480);  // N = 307200: 3072 dead, 1536 hot
  const Frame first = dead.Apply(Flat(128, size));
  const cv::Mat dead_mask = AllChannels(first.image, 0), hot_mask = AllChannels(first.image, 255);
  EXPECT_EQ(cv::countNonZero(dead_mask), 3072);
  EXPECT_EQ(cv::countNonZero(hot_mask), 1536);
  EXPECT_EQ(cv::countNonZero(AllChannels(first.image, 128)), 307200 - 3072 - 1536);
  EXPECT_EQ(dead.Param("dead_count"), 3072);
  EXPECT_EQ(dead.Param("hot_count"), 1536);
  EXPECT_EQ(dead.Param("fraction"), 0.01);
  EXPECT_EQ(dead.Param("hot_fraction"), 0.005);
  for (int i = 0; i < 3; ++i) {  // later frames: the same pixels
    const Frame later = dead.Apply(Flat(60 + i, size));
    EXPECT_TRUE(SameImage(AllChannels(later.image, 0), dead_mask));
    EXPECT_TRUE(SameImage(AllChannels(later.image, 255), hot_mask));
  }
  Harness other(CreateDeadPixels({.fraction = 0.01, .hot_fraction = 0.005}), 2);
  EXPECT_FALSE(SameImage(AllChannels(other.Apply(Flat(128, size)).image, 0), dead_mask));
}

TEST(DeadPixelsTest, RoundsHalfAwayFromZeroCapsHotAndRedrawsOnNewSize) {
  Harness dead(CreateDeadPixels({.fraction = 0.005, .hot_fraction = 0.995}));
  const Frame f = dead.Apply(Flat(128, {10, 10}, CV_8UC1));  // 0.5 -> 1 dead; 99.5 -> 99 hot
  EXPECT_EQ(cv::countNonZero(f.image == 0), 1);
  EXPECT_EQ(cv::countNonZero(f.image == 255), 99);
  Harness defaults(CreateDeadPixels({}));
  EXPECT_EQ(cv::countNonZero(defaults.Apply(Flat(128, {512, 512}, CV_8UC1)).image == 0), 262);
  EXPECT_EQ(cv::countNonZero(defaults.Apply(Flat(128, {100, 100}, CV_8UC1)).image == 0), 10);
  EXPECT_EQ(defaults.Param("dead_count"), 10);
}

TEST(FixedPatternNoiseTest, SamePatternEveryFrameAndAnotherPerSeed) {
  Harness fpn(CreateFixedPatternNoise({}));
  const Frame a = fpn.Apply(Flat(128));
  fpn.Apply(Flat(30));
  const Frame b = fpn.Apply(Flat(128));
  EXPECT_TRUE(SameImage(a.image, b.image));
  EXPECT_FALSE(SameImage(a.image, Flat(128).image));
  cv::Mat diff_a, diff_b;
  cv::subtract(a.image, Flat(128).image, diff_a, cv::noArray(), CV_16S);
  cv::subtract(b.image, Flat(128).image, diff_b, cv::noArray(), CV_16S);
  EXPECT_EQ(cv::norm(diff_a, diff_b, cv::NORM_INF), 0);
  // Per pixel, not per channel.
  std::vector<cv::Mat> channels;
  cv::split(a.image, channels);
  EXPECT_TRUE(SameImage(channels[0], channels[1]));
  EXPECT_TRUE(SameImage(channels[0], channels[2]));
  Harness other(CreateFixedPatternNoise({}), 2);
  EXPECT_FALSE(SameImage(other.Apply(Flat(128)).image, a.image));
  EXPECT_EQ(
      fpn.record()[0],
      (InjectionRecord{"fixed_pattern_noise",
                       {{"gain_sigma", 0.02}, {"offset_sigma", 0.01}, {"column_sigma", 0.005}}}));
}

double StdDev(const cv::Mat& m) {
  cv::Scalar mean, sd;
  cv::meanStdDev(m, mean, sd);
  return sd[0];
}

TEST(FixedPatternNoiseTest, GainOffsetAndColumnStatisticsMatchTheSigmas) {
  // Two flat frames a and b through the same pattern: J = G u + O + C gives
  // G = (Ja - Jb) / (a - b) and O + C = (a Jb - b Ja) / (a - b) per pixel.
  const FixedPatternNoiseOptions options{};
  Harness fpn(CreateFixedPatternNoise(options));
  const double a = 200 / 255.0, b = 50 / 255.0;
  cv::Mat ja, jb;
  fpn.Apply(Flat(200, {512, 512}, CV_8UC1)).image.convertTo(ja, CV_64F, 1 / 255.0);
  fpn.Apply(Flat(50, {512, 512}, CV_8UC1)).image.convertTo(jb, CV_64F, 1 / 255.0);
  const cv::Mat gain = (ja - jb) / (a - b);
  const cv::Mat offset_and_column = (a * jb - b * ja) / (a - b);
  cv::Mat column;  // 1 x 512: C plus the mean of 512 offsets
  cv::reduce(offset_and_column, column, 0, cv::REDUCE_AVG);
  const cv::Mat offset = offset_and_column - cv::repeat(column, 512, 1);
  EXPECT_NEAR(cv::mean(gain)[0], 1, 0.001);
  EXPECT_NEAR(StdDev(gain), options.gain_sigma, 0.1 * options.gain_sigma);
  EXPECT_NEAR(StdDev(offset), options.offset_sigma, 0.1 * options.offset_sigma);
  EXPECT_NEAR(StdDev(column), options.column_sigma, 0.1 * options.column_sigma);
  Harness none(CreateFixedPatternNoise({.gain_sigma = 0, .offset_sigma = 0, .column_sigma = 0}));
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
  Frame f = Flat(0, {256, 1}, CV_8UC1);
  f.image = ramp;
  EXPECT_TRUE(SameImage(none.Apply(f).image, ramp));
}

std::vector<std::unique_ptr<Injector>> AllSix(const std::string& target) {
  std::vector<std::unique_ptr<Injector>> v;
  v.push_back(CreateDeadPixels({.fraction = 0.01, .hot_fraction = 0.01}));
  v.push_back(CreateFixedPatternNoise({}));
  v.push_back(CreateOcclusion({.target = target, .value = 30}));
  v.push_back(CreateFrameFreeze({.probability = 0.2}));
  v.push_back(CreateLatencyJitter({}));
  v.push_back(CreateFrameDrop({.probability = 0.1}));
  return v;
}

struct ChainRun {
  std::vector<cv::Mat> images;
  std::vector<Tick> delays;
  std::vector<InjectionRecord> record;
};

ChainRun RunChain(std::uint64_t seed, int type = CV_8UC3) {
  InjectorChain chain(AllSix("leader"), seed, kCamera);
  const GroundTruth truth = Truth(Shape(4));
  ChainRun run;
  for (int i = 0; i < 40; ++i) {
    Frame f = Scene(truth.object_id, type);
    f.image += cv::Scalar::all(i);
    chain.Apply(f, &truth, &run.record);
    run.images.push_back(f.image);
    run.delays.push_back(f.delay);
  }
  return run;
}

bool SameRun(const ChainRun& a, const ChainRun& b) {
  for (size_t i = 0; i < a.images.size(); ++i) {
    if (a.images[i].empty() != b.images[i].empty()) return false;
    if (!a.images[i].empty() && !SameImage(a.images[i], b.images[i])) return false;
  }
  return a.delays == b.delays && a.record == b.record;
}

TEST(SensorEffectsTest, SameSeedSameRunAnotherSeedDiffers) {
  const ChainRun a = RunChain(42);
  EXPECT_TRUE(SameRun(a, RunChain(42)));
  const ChainRun b = RunChain(43);
  EXPECT_FALSE(SameRun(a, b));
  EXPECT_NE(a.record, b.record);
  EXPECT_NE(a.delays, b.delays);
}

TEST(SensorEffectsTest, GreyInputWorksAndEmptyFramesAreLeftAlone) {
  const ChainRun grey = RunChain(42, CV_8UC1);
  int kept = 0;
  for (const cv::Mat& image : grey.images) {
    if (image.empty()) continue;
    ++kept;
    EXPECT_EQ(image.type(), CV_8UC1);
    EXPECT_EQ(image.size(), cv::Size(480, 360));
  }
  EXPECT_GT(kept, 20);
  const GroundTruth truth = Truth(Shape(3));
  Harness occlusion(CreateOcclusion({.target = "leader"}));
  const Frame in = Scene(truth.object_id, CV_8UC1);
  const Frame out = occlusion.Apply(in, &truth);
  EXPECT_NEAR(cv::countNonZero((truth.object_id == 1) & (out.image == 0)) / 144.0,
              occlusion.Param("fraction"), 0.02);

  InjectorChain chain(AllSix(""), 1, kCamera);
  Frame dropped;
  dropped.valid = false;
  std::vector<InjectionRecord> record;
  chain.Apply(dropped, nullptr, &record);
  EXPECT_TRUE(dropped.image.empty());
  EXPECT_EQ(dropped.delay, 0);
  EXPECT_TRUE(record.empty());
}

TEST(SensorEffectsOptionsTest, ValidateNamesTheOption) {
  EXPECT_TRUE(DeadPixelsOptions{}.Validate().ok());
  EXPECT_TRUE(FixedPatternNoiseOptions{}.Validate().ok());
  EXPECT_TRUE(OcclusionOptions{}.Validate().ok());
  EXPECT_TRUE(FrameDropOptions{}.Validate().ok());
  EXPECT_TRUE(FrameFreezeOptions{}.Validate().ok());
  EXPECT_TRUE(LatencyJitterOptions{}.Validate().ok());
  EXPECT_TRUE((DeadPixelsOptions{.fraction = 0.5, .hot_fraction = 0.5}).Validate().ok());
  EXPECT_EQ(DeadPixelsOptions{.fraction = 1.5}.Validate().message(),
            "dead_pixels: fraction must be in [0, 1], got 1.5");
  EXPECT_EQ((DeadPixelsOptions{.fraction = 0.6, .hot_fraction = 0.5}).Validate().message(),
            "dead_pixels: fraction + hot_fraction must be <= 1, got 1.1");
  EXPECT_EQ(DeadPixelsOptions{.hot_fraction = NAN}.Validate().message(),
            "dead_pixels: hot_fraction must be finite, got nan");
  EXPECT_EQ(FixedPatternNoiseOptions{.gain_sigma = -0.1}.Validate().message(),
            "fixed_pattern_noise: gain_sigma must be >= 0, got -0.1");
  EXPECT_EQ(FixedPatternNoiseOptions{.column_sigma = NAN}.Validate().message(),
            "fixed_pattern_noise: column_sigma must be finite, got nan");
  EXPECT_EQ((OcclusionOptions{.fraction_min = 0.6, .fraction_max = 0.4}).Validate().message(),
            "occlusion: fraction_max must be >= fraction_min (0.6), got 0.4");
  EXPECT_EQ(OcclusionOptions{.fraction_max = 1.2}.Validate().message(),
            "occlusion: fraction_max must be in [0, 1], got 1.2");
  EXPECT_EQ(OcclusionOptions{.fraction_min = NAN}.Validate().message(),
            "occlusion: fraction_min must be finite, got nan");
  EXPECT_EQ(OcclusionOptions{.value = 300}.Validate().message(),
            "occlusion: value must be in [0, 255], got 300");
  EXPECT_EQ(FrameDropOptions{.probability = 1.5}.Validate().message(),
            "frame_drop: probability must be in [0, 1], got 1.5");
  EXPECT_EQ(FrameFreezeOptions{.probability = -0.1}.Validate().message(),
            "frame_freeze: probability must be in [0, 1], got -0.1");
  EXPECT_EQ(FrameFreezeOptions{.max_frames = 0}.Validate().message(),
            "frame_freeze: max_frames must be >= 1, got 0");
  EXPECT_EQ(LatencyJitterOptions{.sigma_ms = -1}.Validate().message(),
            "latency_jitter: sigma_ms must be >= 0, got -1");
  EXPECT_EQ(LatencyJitterOptions{.sigma_ms = NAN}.Validate().message(),
            "latency_jitter: sigma_ms must be finite, got nan");
}

}  // namespace
}  // namespace uavtb::render
