// The DM642 moments kernel against moments/moments.h (double): raw moments
// m00..m03 exact, central moments within 1 of the exact value, the centroid
// within half a Q16 LSB, the tilt against PrincipalAxisAngleRad; the CORDIC
// atan2's precision; the domain limits; hand-worked cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

constexpr double kQ16 = 65536.0;
constexpr double kQ29 = 536870912.0;
constexpr double kQ30 = 1073741824.0;

dm642_raw_moments Raw(const cv::Mat& image, dm642_pixel_weight weight) {
  dm642_raw_moments raw;
  EXPECT_EQ(dm642_raw_moments_u8(image.ptr(), static_cast<int32_t>(image.step), image.cols,
                                 image.rows, weight, &raw),
            0);
  return raw;
}

// A tilted silhouette: a fuselage ellipse, swept wings and a tailplane
// rotated by angle_deg, filling about half of a size x size region.
cv::Mat Silhouette(int size, double angle_deg, int value) {
  cv::Mat mask = cv::Mat::zeros(size, size, CV_8UC1);
  const cv::Point2f c(size * 0.47f, size * 0.52f);
  const double a = angle_deg * CV_PI / 180, s = size / 100.0;
  const auto at = [&](double x, double y) {
    return cv::Point(cvRound(c.x + s * (x * std::cos(a) + y * std::sin(a))),
                     cvRound(c.y + s * (-x * std::sin(a) + y * std::cos(a))));
  };
  const std::vector<cv::Point> wing = {at(-45, 2), at(-6, -12), at(6, -12), at(45, 2),
                                       at(45, 8),  at(6, 4),    at(-6, 4),  at(-45, 8)};
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{wing}, cv::Scalar(value));
  cv::ellipse(mask, at(0, 4), cv::Size(cvRound(5 * s), cvRound(30 * s)), -angle_deg, 0, 360,
              cv::Scalar(value), cv::FILLED);
  cv::fillPoly(
      mask, std::vector<std::vector<cv::Point>>{{at(-16, 26), at(16, 26), at(16, 32), at(-16, 32)}},
      cv::Scalar(value));
  return mask;
}

void ExpectRawExact(const dm642_raw_moments& r, const Moments& m) {
  EXPECT_EQ(static_cast<double>(r.m00), m.m00);
  EXPECT_EQ(static_cast<double>(r.m10), m.m10);
  EXPECT_EQ(static_cast<double>(r.m01), m.m01);
  EXPECT_EQ(static_cast<double>(r.m20), m.m20);
  EXPECT_EQ(static_cast<double>(r.m11), m.m11);
  EXPECT_EQ(static_cast<double>(r.m02), m.m02);
  EXPECT_EQ(static_cast<double>(r.m30), m.m30);
  EXPECT_EQ(static_cast<double>(r.m21), m.m21);
  EXPECT_EQ(static_cast<double>(r.m12), m.m12);
  EXPECT_EQ(static_cast<double>(r.m03), m.m03);
}

void ExpectCentralWithinOne(const dm642_central_moments& c, const Moments& m) {
  EXPECT_NEAR(static_cast<double>(c.mu20), m.mu20, 1.0);
  EXPECT_NEAR(static_cast<double>(c.mu11), m.mu11, 1.0);
  EXPECT_NEAR(static_cast<double>(c.mu02), m.mu02, 1.0);
  EXPECT_NEAR(static_cast<double>(c.mu30), m.mu30, 1.0);
  EXPECT_NEAR(static_cast<double>(c.mu21), m.mu21, 1.0);
  EXPECT_NEAR(static_cast<double>(c.mu12), m.mu12, 1.0);
  EXPECT_NEAR(static_cast<double>(c.mu03), m.mu03, 1.0);
  EXPECT_NEAR(c.xc_q16 / kQ16, m.centroid_px.x(), 0.5 / kQ16 + 1e-12);
  EXPECT_NEAR(c.yc_q16 / kQ16, m.centroid_px.y(), 0.5 / kQ16 + 1e-12);
}

TEST(Dm642Moments, BinarySilhouettesMatchTheDoubleReference) {
  for (int size : {12, 60, 131, 256}) {
    for (double angle : {0.0, 17.0, 45.0, 90.0, 133.0, -71.0}) {
      const cv::Mat mask = Silhouette(size, angle, 255);
      const Moments want = ComputeMoments(mask, PixelWeight::kBinary);
      ASSERT_GT(want.m00, 0);
      const dm642_raw_moments raw = Raw(mask, DM642_WEIGHT_BINARY);
      SCOPED_TRACE(::testing::Message() << size << " px, " << angle << " deg");
      ExpectRawExact(raw, want);
      dm642_central_moments central;
      ASSERT_EQ(dm642_central_moments_from_raw(&raw, &central), 0);
      ExpectCentralWithinOne(central, want);
      // The tilt from the rounded mu: with X = mu20 - mu02, Y = -2 mu11 and
      // errors |dX|, |dY| <= 1.25, phi = atan2(Y, X) / 2 moves by at most
      // 1.25 (|X| + |Y|) / (2 (X^2 + Y^2)) <= 0.884 / hypot(X, Y); plus the
      // CORDIC's 3e-8 / 2.
      const double r = std::hypot(want.mu20 - want.mu02, 2 * want.mu11);
      EXPECT_NEAR(dm642_tilt_q30(&central) / kQ30, PrincipalAxisAngleRad(want), 0.9 / r + 2e-8);
    }
  }
}

TEST(Dm642Moments, TheDomainCornersAreExact) {
  // A full 256 x 256 mask and a full 96 x 96 image of 255: the largest totals
  // (m30 = 2.73e11 and 5.09e11, near 2^39 = 5.50e11).
  const cv::Mat full(256, 256, CV_8UC1, cv::Scalar(1));
  const dm642_raw_moments binary = Raw(full, DM642_WEIGHT_BINARY);
  ExpectRawExact(binary, ComputeMoments(full, PixelWeight::kBinary));
  EXPECT_EQ(binary.m30, 272734617600);  // 256 (256 * 255 / 2)^2
  dm642_central_moments central;
  ASSERT_EQ(dm642_central_moments_from_raw(&binary, &central), 0);  // m00 = 65536 exactly
  ExpectCentralWithinOne(central, ComputeMoments(full, PixelWeight::kBinary));
  const cv::Mat white(96, 96, CV_8UC1, cv::Scalar(255));
  const dm642_raw_moments grey = Raw(white, DM642_WEIGHT_GREY);
  ExpectRawExact(grey, ComputeMoments(white, PixelWeight::kGrey));
  EXPECT_EQ(grey.m03, 509027328000);  // 255 * 96 * (96 * 95 / 2)^2
}

TEST(Dm642Moments, GreyImagesMatchTheDoubleReference) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    cv::Mat grey(96, 83, CV_8UC1);
    cv::RNG(seed).fill(grey, cv::RNG::UNIFORM, 0, 256);
    const Moments want = ComputeMoments(grey, PixelWeight::kGrey);
    ExpectRawExact(Raw(grey, DM642_WEIGHT_GREY), want);
    // A faint grey blob keeps m00 within the central step's 65536.
    cv::Mat faint = Silhouette(60, 30, 0);
    cv::GaussianBlur(Silhouette(60, 30, 40), faint, cv::Size(5, 5), 1.5);
    const Moments want_faint = ComputeMoments(faint, PixelWeight::kGrey);
    const dm642_raw_moments raw = Raw(faint, DM642_WEIGHT_GREY);
    ExpectRawExact(raw, want_faint);
    dm642_central_moments central;
    ASSERT_EQ(dm642_central_moments_from_raw(&raw, &central), 0);
    ExpectCentralWithinOne(central, want_faint);
  }
}

TEST(Dm642Moments, RoiViewsUseTheirOwnOrigin) {
  const cv::Mat frame = Silhouette(200, 20, 255);
  const cv::Mat roi = frame(cv::Rect(37, 51, 130, 101));
  ExpectRawExact(Raw(roi, DM642_WEIGHT_BINARY), ComputeMoments(roi, PixelWeight::kBinary));
}

TEST(Dm642Moments, HandWorkedCases) {
  // Pixels (0, 0), (1, 0), (2, 0): m00 = 3, m10 = 3, m20 = 5, m30 = 9;
  // centroid (1, 0); mu20 = 5 - 3 = 2, mu30 = 0 (symmetric).
  const uint8_t row3[3] = {1, 1, 1};
  dm642_raw_moments raw;
  ASSERT_EQ(dm642_raw_moments_u8(row3, 3, 3, 1, DM642_WEIGHT_BINARY, &raw), 0);
  EXPECT_EQ(raw.m00, 3);
  EXPECT_EQ(raw.m10, 3);
  EXPECT_EQ(raw.m20, 5);
  EXPECT_EQ(raw.m30, 9);
  dm642_central_moments c;
  ASSERT_EQ(dm642_central_moments_from_raw(&raw, &c), 0);
  EXPECT_EQ(c.xc_q16, 65536);
  EXPECT_EQ(c.mu20, 2);
  EXPECT_EQ(c.mu30, 0);
  EXPECT_EQ(dm642_tilt_q30(&c), 0) << "a horizontal bar lies along +x";
  // Grey weights 1, 2 at x = 0, 1: m00 = 3, m10 = 2, xc = 2/3 -> Q16
  // 43690.67 -> 43691; mu20 = m20 - m10^2/m00 = 2 - 4/3 = 0.667 -> 1.
  const uint8_t grey2[2] = {1, 2};
  ASSERT_EQ(dm642_raw_moments_u8(grey2, 2, 2, 1, DM642_WEIGHT_GREY, &raw), 0);
  ASSERT_EQ(dm642_central_moments_from_raw(&raw, &c), 0);
  EXPECT_EQ(c.xc_q16, 43691);
  EXPECT_EQ(c.mu20, 1);
  // A diagonal from lower left to upper right: mu20 = mu02, mu11 < 0, so
  // atan2 lies on the +y axis: pi/4 in Q30 = pi/2 in Q29, exactly
  // 1686629713 / 2 = 843314856.
  uint8_t diag[16] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0};
  ASSERT_EQ(dm642_raw_moments_u8(diag, 4, 4, 4, DM642_WEIGHT_BINARY, &raw), 0);
  ASSERT_EQ(dm642_central_moments_from_raw(&raw, &c), 0);
  EXPECT_EQ(c.mu20, c.mu02);
  EXPECT_EQ(dm642_tilt_q30(&c), 843314856);
}

TEST(Dm642Moments, DomainAndEmptyAreReported) {
  const cv::Mat wide(10, 257, CV_8UC1, cv::Scalar(1));
  dm642_raw_moments raw;
  EXPECT_EQ(dm642_raw_moments_u8(wide.ptr(), 257, 257, 10, DM642_WEIGHT_BINARY, &raw),
            DM642_ERR_DOMAIN);
  EXPECT_EQ(raw.m00, 0) << "zeroed on error";
  EXPECT_EQ(dm642_raw_moments_u8(wide.ptr(), 257, 97, 10, DM642_WEIGHT_GREY, &raw),
            DM642_ERR_DOMAIN);
  EXPECT_EQ(dm642_raw_moments_u8(wide.ptr(), 257, 96, 10, DM642_WEIGHT_GREY, &raw), 0);
  const cv::Mat empty = cv::Mat::zeros(8, 8, CV_8UC1);
  ASSERT_EQ(dm642_raw_moments_u8(empty.ptr(), 8, 8, 8, DM642_WEIGHT_BINARY, &raw), 0);
  dm642_central_moments c;
  EXPECT_EQ(dm642_central_moments_from_raw(&raw, &c), DM642_ERR_EMPTY);
  raw.m00 = 65537;
  EXPECT_EQ(dm642_central_moments_from_raw(&raw, &c), DM642_ERR_DOMAIN);
}

TEST(Dm642Atan2, Within16LsbOfAtan2OverAllQuadrantsAndScalesExactOnAxes) {
  double worst = 0;
  for (int64_t magnitude :
       {int64_t{3}, int64_t{1000}, int64_t{1} << 20, int64_t{1} << 30, int64_t{0x7FFFFFFFFF} / 2}) {
    for (int k = 0; k < 3600; ++k) {
      const double a = (k - 1800) * CV_PI / 1800 + 1e-4;
      const int64_t x = std::llround(magnitude * std::cos(a));
      const int64_t y = std::llround(magnitude * std::sin(a));
      if (x == 0 && y == 0) continue;
      const double got = dm642_atan2_q29(y, x) / kQ29;
      double err = std::abs(got - std::atan2(static_cast<double>(y), static_cast<double>(x)));
      err = std::min(err, 2 * CV_PI - err);  // -pi and pi are the same direction
      worst = std::max(worst, err);
    }
  }
  EXPECT_LE(worst, 16 / kQ29) << "worst " << worst << " rad";
  RecordProperty("worst_error_rad", std::to_string(worst));
  EXPECT_EQ(dm642_atan2_q29(0, 0), 0);
  EXPECT_EQ(dm642_atan2_q29(0, -5), 1686629713) << "the negative x axis is +pi";
  EXPECT_EQ(dm642_atan2_q29(0, 9), 0) << "+x is 0";
  EXPECT_EQ(dm642_atan2_q29(7, 0), 843314856) << "+y is pi/2";
  EXPECT_EQ(dm642_atan2_q29(-7, 0), -843314856) << "-y is -pi/2";
}

TEST(Dm642Scale, RatioInUq16RoundedAndSaturated) {
  dm642_uq16_16 r;
  ASSERT_EQ(dm642_scale_ratio_uq16(3, 2, &r), 0);
  EXPECT_EQ(r, 98304u) << "1.5";
  ASSERT_EQ(dm642_scale_ratio_uq16(1, 3, &r), 0);
  EXPECT_EQ(r, 21845u) << "21845.33 rounds down";
  ASSERT_EQ(dm642_scale_ratio_uq16(2, 3, &r), 0);
  EXPECT_EQ(r, 43691u) << "43690.67 rounds up";
  ASSERT_EQ(dm642_scale_ratio_uq16(5, 0, &r), 0);
  EXPECT_EQ(r, 0u) << "no observation, as ScaleRatio";
  ASSERT_EQ(dm642_scale_ratio_uq16((1 << 22) - 1, 1, &r), 0);
  EXPECT_EQ(r, 0xFFFFFFFFu) << "ratio >= 65536 saturates";
  EXPECT_EQ(dm642_scale_ratio_uq16(1 << 22, 1, &r), DM642_ERR_DOMAIN);
  // Against ScaleRatio on two silhouettes.
  const Moments ref = ComputeMoments(Silhouette(120, 10, 255));
  const Moments obs = ComputeMoments(Silhouette(77, 10, 255));
  ASSERT_EQ(
      dm642_scale_ratio_uq16(static_cast<int32_t>(ref.m00), static_cast<int32_t>(obs.m00), &r), 0);
  EXPECT_NEAR(r / kQ16, ScaleRatio(ref, obs), 0.5 / kQ16);
}

}  // namespace
}  // namespace uavtb::perception
