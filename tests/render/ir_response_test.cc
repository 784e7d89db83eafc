// Infrared sensor response: option validation, the temperature encoding,
// counts over the range, and the linear and fixed AGC.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/render/renderer.h"
#include "uavtb/render/thermal.h"

namespace uavtb::render::internal {
namespace {

TEST(IrOptionsTest, ValidateRejectsBadOptions) {
  EXPECT_TRUE(IrOptions{}.Validate().ok());
  struct Case {
    void (*edit)(IrOptions&);
    const char* message;
  };
  const std::vector<Case> cases = {
      {[](IrOptions& o) { o.range_min_k = 450; },
       "ir: range_max_k must be > range_min_k (450), got 433.15"},
      {[](IrOptions& o) { o.range_max_k = o.range_min_k; },
       "ir: range_max_k must be > range_min_k"},
      {[](IrOptions& o) { o.range_min_k = -1; },
       "ir: range_min_k must be a temperature > 0 K, got -1"},
      {[](IrOptions& o) { o.default_temperature_k = -5; }, "ir: default_temperature_k must be"},
      {[](IrOptions& o) { o.sky_temperature_k = 0; }, "ir: sky_temperature_k must be"},
      {[](IrOptions& o) { o.range_max_k = NAN; },
       "ir: range_max_k must be a temperature > 0 K, got nan"},
      {[](IrOptions& o) { o.gain = 0; }, "ir: gain must be finite and > 0, got 0"},
      {[](IrOptions& o) { o.agc_low_percent = -1; },
       "ir: agc_low_percent must be in [0, 100], got -1"},
      {[](IrOptions& o) { o.agc_high_percent = 101; },
       "ir: agc_high_percent must be in [0, 100], got 101"},
      {[](IrOptions& o) { o.agc_low_percent = 50, o.agc_high_percent = 50; },
       "ir: agc_high_percent must be > agc_low_percent (50), got 50"},
      {[](IrOptions& o) { o.agc_low_percent = 60, o.agc_high_percent = 40; },
       "ir: agc_high_percent must be > agc_low_percent (60), got 40"},
      {[](IrOptions& o) { o.agc = static_cast<IrOptions::Agc>(7); },
       "ir: agc must be linear or fixed, got 7"},
  };
  for (const Case& c : cases) {
    IrOptions options;
    c.edit(options);
    const Status status = options.Validate();
    ASSERT_FALSE(status.ok()) << c.message;
    EXPECT_EQ(status.message().rfind(c.message, 0), 0u) << status.message();
  }
}

TEST(ThermalResponseTest, EncodingRoundTripsToAThirdOfALevel) {
  const ThermalEncoding encoding(230, 335);
  EXPECT_NEAR(encoding.kelvin_per_step(), 105.0 / 765, 1e-12);
  for (int i = 0; i <= 7500; ++i) {
    const double t_k = 230 + 0.014 * i;
    const std::array<float, 3> rgb = encoding.Rgb(t_k);
    int sum = 0;
    for (float channel : rgb) {
      const float level = channel * 255;
      EXPECT_EQ(level, std::round(level));  // exact 8-bit values
      sum += static_cast<int>(std::lround(level));
    }
    EXPECT_LE(std::abs(encoding.Kelvin(sum) - t_k), encoding.kelvin_per_step() / 2 + 1e-9);
  }
  // The sky is black (the cleared buffer); colder clamps to it, hotter to white.
  EXPECT_EQ(encoding.Rgb(230), (std::array<float, 3>{0, 0, 0}));
  EXPECT_EQ(encoding.Rgb(100), (std::array<float, 3>{0, 0, 0}));
  EXPECT_EQ(encoding.Rgb(500), (std::array<float, 3>{1, 1, 1}));
}

TEST(ThermalResponseTest, CountsAreLinearOverTheRangeAndSaturate) {
  IrOptions options;
  options.range_min_k = 250;
  options.range_max_k = 350;
  EXPECT_EQ(Counts(250, options), 0);
  EXPECT_EQ(Counts(350, options), kMaxCounts);
  EXPECT_EQ(Counts(300, options), 8192);  // 8191.5 rounded
  EXPECT_EQ(Counts(200, options), 0);
  EXPECT_EQ(Counts(400, options), kMaxCounts);
  options.gain = 2;
  EXPECT_EQ(SaturationK(options), 300);
  EXPECT_EQ(Counts(300, options), kMaxCounts);
  EXPECT_EQ(Counts(275, options), 8192);
}

TEST(ThermalResponseTest, LinearAgcMapsThePercentilesToBlackAndWhite) {
  // 10000 pixels with counts 0 .. 9999, once each.
  cv::Mat counts(100, 100, CV_16UC1);
  for (int i = 0; i < 10000; ++i) counts.at<std::uint16_t>(i / 100, i % 100) = i;
  IrOptions options;  // 1 % / 99 %
  cv::Mat image;
  Agc(counts, options, &image);
  ASSERT_EQ(image.type(), CV_8UC1);
  auto at = [&](int c) { return image.at<std::uint8_t>(c / 100, c % 100); };
  // low: the first count with more than 1 % at or below it; high: the first
  // with at least 99 %.
  EXPECT_EQ(at(0), 0);
  EXPECT_EQ(at(100), 0);
  EXPECT_EQ(at(101), 0);     // 255 / 9799 = 0.026 rounds to 0
  EXPECT_EQ(at(5000), 128);  // 127.51
  EXPECT_EQ(at(9898), 255);  // 254.97
  EXPECT_EQ(at(9899), 255);
  EXPECT_EQ(at(9999), 255);
  // A flat frame: mid grey.
  counts.setTo(1234);
  Agc(counts, options, &image);
  EXPECT_EQ(cv::countNonZero(image != 128), 0);
}

TEST(ThermalResponseTest, FixedAgcMapsTheFullCountRange) {
  cv::Mat counts = (cv::Mat_<std::uint16_t>(1, 4) << 0, 8192, kMaxCounts, 4096);
  IrOptions options;
  options.agc = IrOptions::Agc::kFixed;
  cv::Mat image;
  Agc(counts, options, &image);
  EXPECT_EQ(image.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(image.at<std::uint8_t>(0, 1), 128);
  EXPECT_EQ(image.at<std::uint8_t>(0, 2), 255);
  EXPECT_EQ(image.at<std::uint8_t>(0, 3), 64);
}

}  // namespace
}  // namespace uavtb::render::internal
