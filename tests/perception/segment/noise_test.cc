#include "uavtb/perception/segment/noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "support/synthetic_scene.h"
#include "uavtb/core/frames.h"

namespace uavtb::perception {
namespace {

cv::Mat WithNoise(const cv::Mat& image, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  cv::Mat out = image.clone();
  for (int r = 0; r < out.rows; ++r) {
    uchar* p = out.ptr<uchar>(r);
    for (int c = 0; c < out.cols * out.channels(); ++c) {
      p[c] = cv::saturate_cast<uchar>(p[c] + n(rng));
    }
  }
  return out;
}

TEST(EstimateNoiseSigmaTest, CleanSceneIsNearZero) {
  cv::Mat img = testing::SkyGroundImage(640, 480, 250);
  testing::AddStructures(img, 250);
  EXPECT_LT(EstimateNoiseSigma(img), 1.0);
  EXPECT_LT(EstimateNoiseSigma(img, 4), 1.0);
}

TEST(EstimateNoiseSigmaTest, RecoversWhiteNoiseOnAStructuredScene) {
  cv::Mat img = testing::SkyGroundImage(640, 480, 250);
  testing::AddStructures(img, 250);
  for (const double sigma : {5.0, 12.0, 25.0}) {
    const cv::Mat noisy = WithNoise(img, sigma, 7);
    EXPECT_NEAR(EstimateNoiseSigma(noisy), sigma, 0.08 * sigma) << sigma;
    EXPECT_NEAR(EstimateNoiseSigma(noisy, 4), sigma, 0.1 * sigma) << sigma;
  }
}

TEST(EstimateNoiseSigmaTest, MaskLimitsThePairs) {
  cv::Mat img(100, 200, CV_8UC1, cv::Scalar(100));
  cv::Mat noisy = WithNoise(img, 10, 3);
  noisy(cv::Rect(0, 0, 100, 100)).setTo(100);  // the left half clean
  cv::Mat right(100, 200, CV_8UC1, cv::Scalar(0));
  right(cv::Rect(100, 0, 100, 100)).setTo(255);
  EXPECT_NEAR(EstimateNoiseSigma(noisy, 1, right), 10, 1.0);
  EXPECT_LT(EstimateNoiseSigma(noisy, 1, ~right), 0.5);
  EXPECT_EQ(EstimateNoiseSigma(cv::Mat()), 0.0);
}

TEST(NoiseTrackerTest, StartsAtTheFirstEstimateThenAverages) {
  NoiseTracker t(0.5);
  EXPECT_EQ(t.Update(10), 10);
  EXPECT_EQ(t.Update(20), 15);
  t.Reset();
  EXPECT_EQ(t.level(), 0);
  EXPECT_EQ(t.Update(4), 4);
}

TEST(NoiseAdaptOptionsTest, SmoothsAboveTheFloorWithinItsBounds) {
  NoiseAdaptOptions o;
  EXPECT_EQ(o.SmoothingPx(o.noise_floor), 0.0);
  EXPECT_EQ(o.ResidualSigma(2.0), 2.0);
  EXPECT_DOUBLE_EQ(o.SmoothingPx(8.0), 0.8);    // 8 / 16 below the lower bound
  EXPECT_DOUBLE_EQ(o.SmoothingPx(20.0), 1.25);  // 20 / 16
  EXPECT_DOUBLE_EQ(o.SmoothingPx(80.0), 1.5);   // capped
  EXPECT_NEAR(o.ResidualSigma(20.0), 20.0 / (2 * std::sqrt(kPi) * 1.25), 1e-12);
  o.enabled = false;
  EXPECT_EQ(o.SmoothingPx(80.0), 0.0);
}

// The residual the options promise is what a Gaussian blur leaves of white noise.
TEST(NoiseAdaptOptionsTest, ResidualMatchesTheBlurredNoise) {
  const NoiseAdaptOptions o;
  const double sigma = 20.0;
  cv::Mat flat(400, 400, CV_8UC1, cv::Scalar(128));
  cv::Mat noisy = WithNoise(flat, sigma, 11), blurred;
  cv::GaussianBlur(noisy, blurred, cv::Size(), o.SmoothingPx(sigma));
  cv::Scalar mean, dev;
  cv::meanStdDev(blurred(cv::Rect(10, 10, 380, 380)), mean, dev);
  EXPECT_NEAR(dev[0], o.ResidualSigma(sigma), 0.1 * o.ResidualSigma(sigma));
}

TEST(NoiseAdaptOptionsTest, ValidateNamesTheField) {
  NoiseAdaptOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.blur_ratio = 0;
  EXPECT_NE(o.Validate().message().find("blur_ratio"), std::string::npos);
  o = {};
  o.max_blur_px = 0.5;
  EXPECT_NE(o.Validate().message().find("max_blur_px"), std::string::npos);
  o = {};
  o.noise_floor = -1;
  EXPECT_NE(o.Validate().message().find("noise_floor"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception
