// Vignetting against cos^4, gamma/exposure on every value, and illumination
// change: determinism, drift and step statistics, bounds, dropped frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "inject_photometric_test_util.h"
#include "uavtb/core/rng.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/photometric.h"

namespace uavtb::render {
namespace {

// im2uint8 of a [0, 1]-scale value, written out independently of the injectors.
double MatlabU8(double unit) { return std::floor(std::clamp(unit, 0.0, 1.0) * 255 + 0.5); }

TEST(VignettingTest, CentreKeptCornerDarkenedByStrengthRadiallyMonotonic) {
  for (const double strength : {0.3, 0.8}) {
    SCOPED_TRACE(::testing::Message() << "strength " << strength);
    const auto injector = CreateVignetting({.strength = strength});
    const cv::Mat out = Apply(*injector, FlatFrame(200));
    EXPECT_EQ(out.at<cv::Vec3b>(kHeight / 2, kWidth / 2), cv::Vec3b(200, 200, 200));
    const double corner = 200 * (1 - strength);
    for (const cv::Point p : {cv::Point(0, 0), cv::Point(kWidth - 1, 0), cv::Point(0, kHeight - 1),
                              cv::Point(kWidth - 1, kHeight - 1)}) {
      EXPECT_NEAR(out.at<cv::Vec3b>(p)[0], corner, 1) << p;
    }
    // cos^4 at the middle of the left edge, scaled by the corner's falloff.
    const CameraModel camera = CameraModel::FromFovy(60, kWidth, kHeight);
    const auto falloff = [&](double u, double v) {
      const double t2 = (std::pow((u - camera.cx()) / camera.fx(), 2) +
                         std::pow((v - camera.cy()) / camera.fy(), 2));
      return 1 - 1 / ((1 + t2) * (1 + t2));  // 1 - cos^4, with tan^2 theta = t2
    };
    const double edge_gain = 1 - strength * falloff(0, kHeight / 2) / falloff(0, 0);
    EXPECT_NEAR(out.at<cv::Vec3b>(kHeight / 2, 0)[1], 200 * edge_gain, 0.5 + 1e-9);
    // Never brighter further out, along the diagonal and along the middle row.
    for (int k = 1; k <= 240; ++k) {
      const cv::Point inner((kWidth / 2) * (240 - k + 1) / 240,
                            (kHeight / 2) * (240 - k + 1) / 240);
      const cv::Point outer((kWidth / 2) * (240 - k) / 240, (kHeight / 2) * (240 - k) / 240);
      EXPECT_LE(out.at<cv::Vec3b>(outer)[2], out.at<cv::Vec3b>(inner)[2]) << outer;
    }
    for (int c = kWidth / 2; c + 1 < kWidth; ++c) {
      EXPECT_LE(out.at<cv::Vec3b>(kHeight / 2, c + 1)[0], out.at<cv::Vec3b>(kHeight / 2, c)[0]);
    }
  }
}

TEST(VignettingTest, FrameWithoutModelIsASixtyDegreeCamera) {
  const auto injector = CreateVignetting({});
  Frame bare = FlatFrame(200, CV_8UC1);
  bare.camera_model = CameraModel();
  EXPECT_TRUE(SameImage(Apply(*injector, bare), Apply(*injector, FlatFrame(200, CV_8UC1))));
  // The model's field of view is used: cos^4 flattens towards wide angles,
  // so with the same corner darkening a wider camera's edge midpoint is darker.
  Frame wide = FlatFrame(200, CV_8UC1);
  wide.camera_model = CameraModel::FromFovy(90, kWidth, kHeight);
  const cv::Mat narrow_out = Apply(*injector, bare);
  const cv::Mat wide_out = Apply(*injector, wide);
  EXPECT_EQ(wide_out.at<uchar>(0, 0), narrow_out.at<uchar>(0, 0));
  EXPECT_LT(wide_out.at<uchar>(kHeight / 2, 0), narrow_out.at<uchar>(kHeight / 2, 0));
  const auto none = CreateVignetting({.strength = 0});
  EXPECT_TRUE(SameImage(Apply(*none, wide), wide.image));
}

TEST(GammaExposureTest, MatchesTheFormulaOnEveryValue) {
  Frame ramp;
  ramp.image.create(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) ramp.image.at<uchar>(v) = static_cast<uchar>(v);
  Frame ramp3 = ramp;
  cv::merge(std::vector<cv::Mat>{ramp.image, ramp.image, ramp.image}, ramp3.image);
  const GammaExposureOptions settings[] = {
      {}, {.gain = 1.5, .gamma = 0.8}, {.gain = 0.6, .gamma = 2.2}, {.gain = 2, .gamma = 1}};
  for (const GammaExposureOptions& o : settings) {
    SCOPED_TRACE(::testing::Message() << "gain " << o.gain << ", gamma " << o.gamma);
    const auto injector = CreateGammaExposure(o);
    const cv::Mat grey = Apply(*injector, ramp);
    const cv::Mat colour = Apply(*injector, ramp3);
    ASSERT_EQ(grey.type(), CV_8UC1);
    for (int v = 0; v < 256; ++v) {
      const double expected = MatlabU8(o.gain * std::pow(v / 255.0, o.gamma));
      EXPECT_EQ(grey.at<uchar>(v), expected) << v;
      EXPECT_EQ(colour.at<cv::Vec3b>(v), cv::Vec3b::all(static_cast<uchar>(expected))) << v;
    }
  }
  std::vector<InjectionRecord> record;
  const auto injector = CreateGammaExposure({.gain = 1.2, .gamma = 0.5});
  ApplyTo(*injector, ramp, &record);
  const std::vector<InjectionRecord> expected = {
      {"gamma_exposure", {{"gain", 1.2}, {"gamma", 0.5}}}};
  EXPECT_EQ(record, expected);
}

struct Illumination {
  std::vector<double> gains;
  std::vector<double> steps;
  std::vector<double> dt_s;  // dt_s[k]: stamp k minus stamp k - 1 (dt_s[0] = 0)
};

// Runs one illumination_change instance over `frames` small grey frames with
// stamps at the given gaps.
Illumination RunIllumination(
    const IlluminationChangeOptions& o, int frames, std::uint64_t seed,
    const std::function<double(int)>& gap_s = [](int) { return 0.04; }) {
  const auto injector = CreateIlluminationChange(o);
  Rng rng(seed, "inject.illumination_change", "follower/nose");
  std::vector<InjectionRecord> record;
  InjectContext ctx{rng, nullptr, &record};
  Illumination out;
  Tick stamp = 0;
  for (int k = 0; k < frames; ++k) {
    const Tick gap = k == 0 ? 0 : FromSeconds(gap_s(k));
    stamp += gap;
    Frame f;
    f.stamp = stamp;
    f.image = cv::Mat(4, 4, CV_8UC1, cv::Scalar(100));
    injector->Apply(f, ctx);
    out.dt_s.push_back(ToSeconds(gap));
    const double gain = record.back().params.at(0).value;
    EXPECT_EQ(f.image.at<uchar>(0, 0), MatlabU8(100 / 255.0 * gain)) << k;
  }
  for (const InjectionRecord& r : record) {
    EXPECT_EQ(r.injector, "illumination_change");
    EXPECT_EQ(r.params.at(0).name, "gain");
    EXPECT_EQ(r.params.at(1).name, "step");
    out.gains.push_back(r.params[0].value);
    out.steps.push_back(r.params[1].value);
  }
  return out;
}

// Standard deviation of xs (population).
double Stddev(const std::vector<double>& xs) {
  double mean = 0;
  for (double x : xs) mean += x / xs.size();
  double var = 0;
  for (double x : xs) var += (x - mean) * (x - mean) / xs.size();
  return std::sqrt(var);
}

TEST(IlluminationChangeTest, SameSeedSameGainsOtherSeedOthers) {
  const IlluminationChangeOptions o{.rate = 0.2, .step_probability = 0.05};
  const Illumination a = RunIllumination(o, 200, 7);
  EXPECT_EQ(a.gains, RunIllumination(o, 200, 7).gains);
  EXPECT_EQ(a.steps, RunIllumination(o, 200, 7).steps);
  EXPECT_NE(a.gains, RunIllumination(o, 200, 8).gains);
}

TEST(IlluminationChangeTest, FirstFrameHasTheInitialGain) {
  EXPECT_EQ(RunIllumination({}, 1, 1).gains.at(0), 1.0);
  EXPECT_NEAR(RunIllumination({.initial_gain = 1.5}, 1, 1).gains.at(0), 1.5, 1e-12);
  EXPECT_EQ(RunIllumination({.step_probability = 1}, 1, 1).steps.at(0), 0);
}

TEST(IlluminationChangeTest, LogGainIncrementsHaveTheRateTimesRootDt) {
  // Alternating 20 ms and 80 ms gaps: each class has std rate sqrt(dt).
  const double rate = 0.05;
  const IlluminationChangeOptions o{.rate = rate, .min_gain = 1e-4, .max_gain = 1e4};
  const Illumination run =
      RunIllumination(o, 6001, 3, [](int k) { return k % 2 == 0 ? 0.02 : 0.08; });
  std::vector<double> short_gaps, long_gaps;
  for (size_t k = 1; k < run.gains.size(); ++k) {
    const double increment = std::log(run.gains[k]) - std::log(run.gains[k - 1]);
    (run.dt_s[k] < 0.05 ? short_gaps : long_gaps).push_back(increment);
  }
  ASSERT_EQ(short_gaps.size(), 3000u);
  EXPECT_NEAR(Stddev(short_gaps), rate * std::sqrt(0.02), 0.1 * rate * std::sqrt(0.02));
  EXPECT_NEAR(Stddev(long_gaps), rate * std::sqrt(0.08), 0.1 * rate * std::sqrt(0.08));
  for (const double step : run.steps) EXPECT_EQ(step, 0);
}

TEST(IlluminationChangeTest, StepsHappenWithTheirProbabilityAndSize) {
  const double p = 0.1, step_max = 0.5;
  const IlluminationChangeOptions o{
      .rate = 0, .step_probability = p, .step_max = step_max, .min_gain = 1e-12, .max_gain = 1e12};
  const int frames = 4001;
  const Illumination run = RunIllumination(o, frames, 11);
  int steps = 0;
  double largest = 0;
  for (int k = 1; k < frames; ++k) {
    const double change = std::log(run.gains[k]) - std::log(run.gains[k - 1]);
    if (run.steps[k] == 1) {
      ++steps;
      EXPECT_LE(std::abs(change), std::log1p(step_max) + 1e-12) << k;
      largest = std::max(largest, std::abs(change));
    } else {
      EXPECT_EQ(run.steps[k], 0);
      EXPECT_EQ(change, 0) << k;  // rate 0: no drift between steps
    }
  }
  // Binomial(4000, 0.1): mean 400, sd 19; 5 sd either side.
  const double n = frames - 1;
  EXPECT_NEAR(steps, n * p, 5 * std::sqrt(n * p * (1 - p)));
  EXPECT_GT(largest, 0.95 * std::log1p(step_max));  // uniform: the range is used
}

TEST(IlluminationChangeTest, GainStaysWithinItsBounds) {
  const IlluminationChangeOptions o{
      .rate = 2, .step_probability = 0.2, .step_max = 1, .min_gain = 0.5, .max_gain = 2};
  const Illumination run = RunIllumination(o, 2000, 5);
  const auto [lo, hi] = std::minmax_element(run.gains.begin(), run.gains.end());
  EXPECT_NEAR(*lo, 0.5, 1e-12);  // both bounds are reached and held
  EXPECT_NEAR(*hi, 2.0, 1e-12);
  EXPECT_GE(*lo, 0.5 * (1 - 1e-12));
  EXPECT_LE(*hi, 2.0 * (1 + 1e-12));
}

TEST(IlluminationChangeTest, DroppedFrameDrawsNothing) {
  const auto injector = CreateIlluminationChange({.rate = 0.3});
  Rng rng(1, "inject.illumination_change", "follower/nose");
  const Rng fresh = rng;
  std::vector<InjectionRecord> record;
  InjectContext ctx{rng, nullptr, &record};
  Frame dropped;
  dropped.valid = false;
  injector->Apply(dropped, ctx);
  EXPECT_TRUE(dropped.image.empty());
  EXPECT_TRUE(record.empty());
  Rng copy = fresh;
  EXPECT_EQ(rng.NextU64(), copy.NextU64());
}

}  // namespace
}  // namespace uavtb::render
