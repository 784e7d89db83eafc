// Injectors through their public factories: noise statistics against the
// settings, motion kernels against fspecial('motion'), chain determinism and
// option validation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "support/images.h"
#include "uavtb/core/rng.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/motion_blur.h"
#include "uavtb/render/inject/noise.h"

namespace uavtb::render {
namespace {

// Reference kernels, computed by a throwaway Python script that mirrors
// fspecial.m's 'motion' case line by line (meshgrid, lastpix, rot90 and the
// h(end+(1:end)-1, ...) growth), independently of MotionKernel().
// One kernel row per line.
// clang-format off
// fspecial('motion', 9, 0): 1 x 9
constexpr double kMotion9x0[] = {
    0.111111111111, 0.111111111111, 0.111111111111, 0.111111111111, 0.111111111111, 0.111111111111, 0.111111111111, 0.111111111111, 0.111111111111,
};
// fspecial('motion', 9, 45): 7 x 7
constexpr double kMotion9x45[] = {
    0, 0, 0, 0, 0, 0.02920335523, 0.075513639887,
    0, 0, 0, 0, 0.02920335523, 0.0997064914931, 0.02920335523,
    0, 0, 0, 0.02920335523, 0.0997064914931, 0.02920335523, 0,
    0, 0, 0.02920335523, 0.0997064914931, 0.02920335523, 0, 0,
    0, 0.02920335523, 0.0997064914931, 0.02920335523, 0, 0, 0,
    0.02920335523, 0.0997064914931, 0.02920335523, 0, 0, 0, 0,
    0.075513639887, 0.02920335523, 0, 0, 0, 0, 0,
};
// fspecial('motion', 7, 11): 3 x 7
constexpr double kMotion7x11[] = {
    0, 0, 0, 0.00258849872336, 0.0294710858068, 0.0563536728903, 0.0801492983879,
    0.0598666552837, 0.0871222458964, 0.11400483298, 0.140887420063, 0.11400483298, 0.0871222458964, 0.0598666552837,
    0.0801492983879, 0.0563536728903, 0.0294710858068, 0.00258849872336, 0, 0, 0,
};
// fspecial('motion', 21, 16): 7 x 21
constexpr double kMotion21x16[] = {
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.00215216050305, 0.0151395192406, 0.0281268779781, 0.0255554454162,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.00848238673907, 0.0214697454766, 0.0344571042141, 0.0467906504207, 0.0338032916831, 0.0208159329456, 0.00707687571753,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.00182525423755, 0.0148126129751, 0.0277999717126, 0.0407873304502, 0.0404604241847, 0.0274730654471, 0.0144857067096, 0.00149834797205, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0.00815548047357, 0.0211428392111, 0.0341301979486, 0.0471175566862, 0.0341301979486, 0.0211428392111, 0.00815548047357, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0.00149834797205, 0.0144857067096, 0.0274730654471, 0.0404604241847, 0.0407873304502, 0.0277999717126, 0.0148126129751, 0.00182525423755, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0.00707687571753, 0.0208159329456, 0.0338032916831, 0.0467906504207, 0.0344571042141, 0.0214697454766, 0.00848238673907, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0.0255554454162, 0.0281268779781, 0.0151395192406, 0.00215216050305, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
};
// fspecial('motion', 3, 90): 3 x 1
constexpr double kMotion3x90[] = {
    0.333333333333,
    0.333333333333,
    0.333333333333,
};
// fspecial('motion', 5, 135): 5 x 5
constexpr double kMotion5x135[] = {
    0.0303939775605, 0.0500554335869, 0, 0, 0,
    0.0500554335869, 0.177149083243, 0.0518857652008, 0, 0,
    0, 0.0518857652008, 0.177149083243, 0.0518857652008, 0,
    0, 0, 0.0518857652008, 0.177149083243, 0.0500554335869,
    0, 0, 0, 0.0500554335869, 0.0303939775605,
};
// clang-format on

struct KernelCase {
  int length;
  double angle_deg;
  int rows, cols;
  const double* values;
};

TEST(MotionKernelTest, MatchesFspecialMotion) {
  const KernelCase cases[] = {
      {9, 0, 1, 9, kMotion9x0},      {9, 45, 7, 7, kMotion9x45}, {7, 11, 3, 7, kMotion7x11},
      {21, 16, 7, 21, kMotion21x16}, {3, 90, 3, 1, kMotion3x90}, {5, 135, 5, 5, kMotion5x135},
  };
  for (const KernelCase& k : cases) {
    SCOPED_TRACE(::testing::Message() << "LEN " << k.length << ", THETA " << k.angle_deg);
    const cv::Mat h = MotionKernel(k.length, k.angle_deg);
    ASSERT_EQ(h.type(), CV_64F);
    ASSERT_EQ(h.rows, k.rows);
    ASSERT_EQ(h.cols, k.cols);
    for (int r = 0; r < k.rows; ++r) {
      for (int c = 0; c < k.cols; ++c) {
        EXPECT_NEAR(h.at<double>(r, c), k.values[r * k.cols + c], 1e-6) << r << ", " << c;
      }
    }
    EXPECT_NEAR(cv::sum(h)[0], 1.0, 1e-12);
  }
}

TEST(MotionKernelTest, HorizontalIsUniformAndAnglesWrapLikeMatlabMod) {
  const cv::Mat h = MotionKernel(9, 0);
  ASSERT_EQ(h.size(), cv::Size(9, 1));
  for (int c = 0; c < 9; ++c) EXPECT_NEAR(h.at<double>(0, c), 1.0 / 9, 1e-12);
  EXPECT_EQ(cv::norm(MotionKernel(9, -45), MotionKernel(9, 135), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(MotionKernel(9, 225), MotionKernel(9, 45), cv::NORM_INF), 0);
  EXPECT_EQ(MotionKernel(1, 30).size(), cv::Size(1, 1));
}

Frame FlatFrame(int value, int side = 512) {
  Frame f;
  f.camera = "follower/nose";
  f.image = cv::Mat(side, side, CV_8UC3, cv::Scalar::all(value));
  return f;
}

// Mean and variance of `values` over every channel of every pixel.
std::pair<double, double> Moments(const cv::Mat& values) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(values.reshape(1), mean, stddev);
  return {mean[0], stddev[0] * stddev[0]};
}

// Applies one injector, outside a chain, to a deep copy of `frame`.
cv::Mat Apply(Injector& injector, Frame frame, std::uint64_t seed = 1) {
  frame.image = frame.image.clone();  // Frame copies share pixels
  Rng rng(seed, "inject." + injector.name(), frame.camera);
  InjectContext ctx{rng};
  injector.Apply(frame, ctx);
  return frame.image;
}

TEST(NoiseTest, GaussianMatchesMeanAndVariance) {
  for (const double variance : {0.001, 0.01}) {
    for (const double mean : {0.0, 0.05}) {
      SCOPED_TRACE(::testing::Message() << "variance " << variance << ", mean " << mean);
      const Frame in = FlatFrame(128);
      const auto injector = CreateGaussianNoise({.mean = mean, .variance = variance});
      cv::Mat diff;
      cv::subtract(Apply(*injector, in), in.image, diff, cv::noArray(), CV_64F);
      const auto [m, v] = Moments(diff / 255.0);
      EXPECT_NEAR(m, mean, 0.002);
      EXPECT_NEAR(v, variance, 0.05 * variance);
    }
  }
}

TEST(NoiseTest, SpeckleMatchesVarianceOfRelativeChange) {
  for (const double variance : {0.01, 0.04}) {
    SCOPED_TRACE(::testing::Message() << "variance " << variance);
    const Frame in = FlatFrame(128);
    const auto injector = CreateSpeckleNoise({.variance = variance});
    cv::Mat diff;
    cv::subtract(Apply(*injector, in), in.image, diff, cv::noArray(), CV_64F);
    const auto [m, v] = Moments(diff / 128.0);
    EXPECT_NEAR(m, 0, 0.002);
    EXPECT_NEAR(v, variance, 0.05 * variance);
  }
}

TEST(NoiseTest, PoissonVarianceEqualsMeanEqualsInput) {
  for (const int value : {10, 50, 200}) {
    SCOPED_TRACE(::testing::Message() << "value " << value);
    const auto injector = CreatePoissonNoise({});
    cv::Mat out;
    Apply(*injector, FlatFrame(value)).convertTo(out, CV_64F);
    const auto [m, v] = Moments(out);
    EXPECT_NEAR(m, value, 0.02 * value);
    EXPECT_NEAR(v, m, 0.05 * m);
  }
}

// The whole distribution, not just its moments: the frequency of every k
// against the Poisson pmf, within 5 standard errors.
TEST(NoiseTest, PoissonFrequenciesFollowThePmf) {
  for (const int value : {1, 4, 30}) {
    SCOPED_TRACE(::testing::Message() << "value " << value);
    const cv::Mat out = Apply(*CreatePoissonNoise({}), FlatFrame(value));
    std::vector<double> count(256, 0);
    const cv::Mat flat = out.reshape(1, 1);
    for (int i = 0; i < flat.cols; ++i) ++count[flat.at<uchar>(0, i)];
    const double n = flat.cols;
    for (int k = 0; k < 80; ++k) {
      const double p = std::exp(k * std::log(value) - value - std::lgamma(k + 1.0));
      EXPECT_NEAR(count[k] / n, p, 5 * std::sqrt(p * (1 - p) / n) + 1e-6) << "k " << k;
    }
  }
}

TEST(NoiseTest, PoissonSaturatesAndKeepsBlack) {
  const auto injector = CreatePoissonNoise({});
  double lo, hi;
  cv::minMaxLoc(Apply(*injector, FlatFrame(250, 64)).reshape(1), &lo, &hi);
  EXPECT_EQ(hi, 255);
  EXPECT_LT(lo, 250);
  cv::minMaxLoc(Apply(*injector, FlatFrame(0, 64)).reshape(1), &lo, &hi);
  EXPECT_EQ(hi, 0);
}

TEST(MotionBlurTest, BlursAlongTheLineAndKeepsFlatAreasAndBorders) {
  Frame f = FlatFrame(0, 64);
  f.image.col(32).setTo(cv::Scalar::all(90));  // one bright vertical line
  const auto horizontal = CreateMotionBlur({.length = 9, .angle_deg = 0});
  const cv::Mat out = Apply(*horizontal, f);
  EXPECT_EQ(out.at<cv::Vec3b>(10, 32), cv::Vec3b(10, 10, 10));  // 90 / 9
  EXPECT_EQ(out.at<cv::Vec3b>(10, 36), cv::Vec3b(10, 10, 10));
  EXPECT_EQ(out.at<cv::Vec3b>(10, 37), cv::Vec3b(0, 0, 0));
  // A vertical blur leaves a vertical line as it is, borders included
  // (replicated, not zero-padded).
  const auto vertical = CreateMotionBlur({.length = 9, .angle_deg = 90});
  EXPECT_EQ(cv::norm(Apply(*vertical, f), f.image, cv::NORM_INF), 0);
}

std::vector<std::unique_ptr<Injector>> AllFour() {
  std::vector<std::unique_ptr<Injector>> v;
  v.push_back(CreateGaussianNoise({}));
  v.push_back(CreateSpeckleNoise({}));
  v.push_back(CreatePoissonNoise({}));
  v.push_back(CreateMotionBlur({.length = 7, .angle_deg = 30}));
  return v;
}

Frame Gradient(const std::string& camera) {
  Frame f;
  f.camera = camera;
  f.image.create(48, 64, CV_8UC3);
  for (int r = 0; r < f.image.rows; ++r) {
    for (int c = 0; c < f.image.cols; ++c) {
      f.image.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(3 * c), static_cast<uchar>(4 * r),
                                              static_cast<uchar>(100 + r + c));
    }
  }
  return f;
}

struct ChainResult {
  cv::Mat image;
  std::vector<InjectionRecord> record;
};

ChainResult RunChain(std::uint64_t seed, const std::string& camera) {
  InjectorChain chain(AllFour(), seed, camera);
  Frame f = Gradient(camera);
  ChainResult out;
  chain.Apply(f, nullptr, &out.record);
  out.image = f.image;
  return out;
}

using uavtb::testing::SameImage;

TEST(InjectorChainTest, SameSeedAndCameraGiveIdenticalImagesAndRecords) {
  const ChainResult a = RunChain(42, "follower/nose");
  const ChainResult b = RunChain(42, "follower/nose");
  EXPECT_TRUE(SameImage(a.image, b.image));
  EXPECT_EQ(a.record, b.record);
  EXPECT_FALSE(SameImage(a.image, Gradient("follower/nose").image));
}

TEST(InjectorChainTest, SeedAndCameraChangeTheImage) {
  const ChainResult base = RunChain(42, "follower/nose");
  EXPECT_FALSE(SameImage(base.image, RunChain(43, "follower/nose").image));
  EXPECT_FALSE(SameImage(base.image, RunChain(42, "follower/tail").image));
}

TEST(InjectorChainTest, EachMemberRecordsItsParametersInOrder) {
  const ChainResult r = RunChain(42, "follower/nose");
  const std::vector<InjectionRecord> expected = {
      {"gaussian_noise", {{"mean", 0}, {"variance", 0.01}}},
      {"speckle_noise", {{"variance", 0.04}}},
      {"poisson_noise", {}},
      {"motion_blur", {{"length", 7}, {"angle_deg", 30}}},
  };
  EXPECT_EQ(r.record, expected);
  InjectorChain chain(AllFour(), 42, "follower/nose");
  EXPECT_EQ(chain.size(), 4u);
  Frame f = Gradient("follower/nose");
  chain.Apply(f, nullptr, nullptr);  // no record asked for
}

TEST(InjectorChainTest, MemberStreamIsInjectNameAndCamera) {
  // The chain's first member sees exactly Rng(seed, "inject.gaussian_noise", camera).
  std::vector<std::unique_ptr<Injector>> one;
  one.push_back(CreateGaussianNoise({}));
  InjectorChain chain(std::move(one), 7, "follower/nose");
  Frame f = Gradient("follower/nose");
  const auto alone = CreateGaussianNoise({});
  const cv::Mat expected = Apply(*alone, f, 7);
  chain.Apply(f, nullptr, nullptr);
  EXPECT_TRUE(SameImage(f.image, expected));
}

TEST(InjectorChainTest, RepeatedMembersDrawIndependentNoise) {
  // Two identical Gaussian members: independent streams add variance 2 v,
  // a shared stream would add (2 sqrt(v))^2 = 4 v.
  const double variance = 0.001;
  std::vector<std::unique_ptr<Injector>> two;
  two.push_back(CreateGaussianNoise({.variance = variance}));
  two.push_back(CreateGaussianNoise({.variance = variance}));
  InjectorChain chain(std::move(two), 5, "follower/nose");
  Frame f = FlatFrame(128, 256);
  chain.Apply(f, nullptr, nullptr);
  cv::Mat diff;
  cv::subtract(f.image, cv::Scalar::all(128), diff, cv::noArray(), CV_64F);
  EXPECT_NEAR(Moments(diff / 255.0).second, 2 * variance, 0.1 * variance);
}

TEST(InjectorTest, EmptyFrameIsLeftAloneAndNotRecorded) {
  InjectorChain chain(AllFour(), 1, "follower/nose");
  Frame dropped;
  dropped.valid = false;
  std::vector<InjectionRecord> record;
  chain.Apply(dropped, nullptr, &record);
  EXPECT_TRUE(dropped.image.empty());
  EXPECT_TRUE(record.empty());
}

TEST(OptionsTest, ValidateNamesTheOption) {
  EXPECT_TRUE(GaussianNoiseOptions{}.Validate().ok());
  EXPECT_TRUE(SpeckleNoiseOptions{}.Validate().ok());
  EXPECT_TRUE(PoissonNoiseOptions{}.Validate().ok());
  EXPECT_TRUE(MotionBlurOptions{}.Validate().ok());
  EXPECT_EQ(GaussianNoiseOptions{.variance = -1}.Validate().message(),
            "gaussian_noise: variance must be >= 0, got -1");
  EXPECT_EQ(SpeckleNoiseOptions{.variance = -0.5}.Validate().message(),
            "speckle_noise: variance must be >= 0, got -0.5");
  EXPECT_EQ(MotionBlurOptions{.length = 0}.Validate().message(),
            "motion_blur: length must be >= 1, got 0");
  EXPECT_EQ(GaussianNoiseOptions{.mean = NAN}.Validate().message(),
            "gaussian_noise: mean must be finite, got nan");
  EXPECT_EQ(MotionBlurOptions{.angle_deg = INFINITY}.Validate().message(),
            "motion_blur: angle_deg must be finite, got inf");
}

}  // namespace
}  // namespace uavtb::render
