// Principal-axis tilt: ellipses at known angles, cv::ellipse's clockwise
// convention, the quadrant rules, diagonals, vertical and isotropic shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "moments_test_util.h"
#include "uavtb/core/frames.h"
#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

TEST(TiltTest, EllipseAtKnownAngles) {
  const cv::Size size(400, 300);
  const Vec2 centre(200, 150);
  for (int angle = -80; angle <= 90; angle += 10) {
    SCOPED_TRACE(angle);
    const cv::Mat mask = Ellipse(size, centre, 80, 25, angle);
    // The drawing's own convention: the major axis points up-right for
    // positive angles as seen in the image (y down).
    const double c = std::cos(DegToRad(angle)), s = std::sin(DegToRad(angle));
    ASSERT_EQ(mask.at<uint8_t>(cvRound(centre.y() - 70 * s), cvRound(centre.x() + 70 * c)), 1);
    const double phi = RadToDeg(PrincipalAxisAngleRad(ComputeMoments(mask)));
    EXPECT_NEAR(phi, angle, 0.5);
    EXPECT_GT(phi, -90);
    EXPECT_LE(phi, 90);
  }
  // Off-centre, at odd angles near the quadrant boundaries.
  for (const double angle : {-89.0, -46.0, -44.0, -1.0, 1.0, 44.0, 46.0, 89.0}) {
    SCOPED_TRACE(angle);
    const cv::Mat mask = Ellipse(size, {203.3, 148.6}, 90, 30, angle);
    EXPECT_NEAR(RadToDeg(PrincipalAxisAngleRad(ComputeMoments(mask))), angle, 0.5);
  }
}

TEST(TiltTest, OpenCvEllipseAnglesAreClockwise) {
  // cv::ellipse turns its axes clockwise as seen in the image (y down), so
  // its 30 degrees is our -30.
  cv::Mat mask = cv::Mat::zeros(300, 400, CV_8UC1);
  cv::ellipse(mask, cv::Point(200, 150), cv::Size(90, 30), 30, 0, 360, cv::Scalar(255), cv::FILLED);
  EXPECT_NEAR(RadToDeg(PrincipalAxisAngleRad(ComputeMoments(mask))), -30, 0.5);
}

Moments Second(double mu20, double mu02, double mu11) {
  Moments m;
  m.m00 = 1;
  m.mu20 = mu20;
  m.mu02 = mu02;
  m.mu11 = mu11;
  return m;
}

TEST(TiltTest, QuadrantRules) {
  // mu11 > 0 with y down is a descending axis on screen: negative angles.
  const double t = std::atan(0.5) / 2;                                     // 1/2 atan(2 * 1 / 4)
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(5, 1, -1)), t);            // d > 0, b > 0
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(5, 1, 1)), -t);            // d > 0, b < 0
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(1, 5, -1)), kPi / 2 - t);  // d < 0, b > 0
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(1, 5, 1)), -kPi / 2 + t);  // d < 0, b < 0
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(1, 5, 0)), kPi / 2);       // vertical: +90
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(5, 1, 0)), 0);             // horizontal
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(3, 3, -1)), kPi / 4);      // d = 0, b > 0
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(3, 3, 1)), -kPi / 4);      // d = 0, b < 0
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(3, 3, 0)), 0);             // isotropic
  // Rounding-level d and b count as zero.
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(3 + 1e-12, 3, -1)), kPi / 4);
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(Second(1, 5, 1e-12)), kPi / 2);
}

TEST(TiltTest, DiagonalsVerticalAndIsotropic) {
  cv::Mat down = cv::Mat::zeros(50, 50, CV_8UC1), up = down.clone();
  for (int i = 5; i < 45; ++i) {
    down.at<uint8_t>(i, i) = 1;     // top-left to bottom-right: descending
    up.at<uint8_t>(49 - i, i) = 1;  // bottom-left to top-right: ascending
  }
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(ComputeMoments(down)), -kPi / 4);
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(ComputeMoments(up)), kPi / 4);
  // Axis-aligned and centred on a pixel: mu11 = 0 exactly. Vertical is +90
  // degrees, never -90.
  const cv::Mat horizontal = Ellipse({200, 100}, {100, 50}, 70, 20, 0);
  const cv::Mat vertical = Ellipse({100, 200}, {50, 100}, 20, 70, 0);
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(ComputeMoments(horizontal)), 0);
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(ComputeMoments(vertical)), kPi / 2);
  // Isotropic: a disk, and a square off the image centre, where mu20 - mu02
  // is rounding only.
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(ComputeMoments(Disk({100, 100}, {50, 50}, 30))), 0);
  cv::Mat square = cv::Mat::zeros(100, 100, CV_8UC1);
  square(cv::Rect(53, 20, 40, 40)).setTo(1);
  EXPECT_DOUBLE_EQ(PrincipalAxisAngleRad(ComputeMoments(square)), 0);
}

}  // namespace
}  // namespace uavtb::perception
