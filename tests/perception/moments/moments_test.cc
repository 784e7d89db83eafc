// Image moments: raw/central moments against cv::moments, Hu, tilt angle and
// its quadrant rules, complex radial and Zernike invariants.
//
// The rotation and scale tests draw one asymmetric, non-convex polygon (~300
// px across) analytically: each pixel's value is its covered area, exact
// along each of 8 sub-rows per pixel, quantised to 0..255 (kGrey). On a
// binary mask of the same polygon the outline moves by up to half a pixel
// with the rotation, which shifts the weakest Zernike magnitudes by ~2 %
// (measured 1.9e-2) and Hu's h5..h7 by ~7 %; area sampling brings that down
// to the 8-bit quantisation and the midpoint rule's error on boundary pixels,
// 2.6e-4 at worst, so the 1e-3 requirement can hold for every magnitude.
#include "uavtb/perception/moments/moments.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "uavtb/core/frames.h"
#include "uavtb/perception/moments/radial.h"
#include "uavtb/perception/moments/zernike.h"

namespace uavtb::perception {
namespace {

// Scanline rasteriser for a polygon in pixel coordinates (pixel (c, r) is the
// point (c, r)). sub_rows = 0: binary, a pixel is on when its centre is inside
// (even-odd rule). sub_rows > 0: grey, 255 x the covered area, exact in x and
// sampled on sub_rows rows per pixel.
cv::Mat Rasterise(const std::vector<Vec2>& poly, cv::Size size, int sub_rows) {
  cv::Mat coverage = cv::Mat::zeros(size, CV_64F);
  cv::Mat binary = cv::Mat::zeros(size, CV_8UC1);
  const int rows_per_px = std::max(sub_rows, 1);
  std::vector<double> xs;
  for (int r = 0; r < size.height; ++r) {
    for (int k = 0; k < rows_per_px; ++k) {
      const double y = sub_rows == 0 ? r : r - 0.5 + (k + 0.5) / sub_rows;
      xs.clear();
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2& p = poly[i];
        const Vec2& q = poly[(i + 1) % poly.size()];
        if ((p.y() <= y) != (q.y() <= y)) {
          xs.push_back(p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
        }
      }
      std::sort(xs.begin(), xs.end());
      for (size_t i = 0; i + 1 < xs.size(); i += 2) {
        const double x0 = std::clamp(xs[i], -0.5, size.width - 0.5);
        const double x1 = std::clamp(xs[i + 1], -0.5, size.width - 0.5);
        if (sub_rows == 0) {
          for (int c = static_cast<int>(std::ceil(x0)); c < std::ceil(x1); ++c) {
            binary.at<uint8_t>(r, c) = 255;
          }
          continue;
        }
        for (int c = static_cast<int>(std::floor(x0 + 0.5));
             c <= std::floor(x1 + 0.5) && c < size.width; ++c) {
          const double covered = std::min(x1, c + 0.5) - std::max(x0, c - 0.5);
          if (covered > 0) coverage.at<double>(r, c) += covered / sub_rows;
        }
      }
    }
  }
  if (sub_rows == 0) return binary;
  cv::Mat grey;
  coverage.convertTo(grey, CV_8UC1, 255.0);
  return grey;
}

// The test silhouette, ~290 x 260 px, in a frame with v up; no symmetry.
std::vector<Vec2> Silhouette() {
  return {{-150, 10}, {-60, 30}, {-20, 110}, {10, 120},   {15, 35},   {120, 40},  {140, 5},
          {110, -30}, {20, -40}, {0, -140},  {-25, -135}, {-40, -35}, {-140, -15}};
}

// The silhouette scaled, rotated by alpha counter-clockwise as seen in the
// image, and centred at (cx, cy).
std::vector<Vec2> Place(const std::vector<Vec2>& shape, double alpha_deg, double scale, double cx,
                        double cy) {
  const double c = std::cos(DegToRad(alpha_deg)), s = std::sin(DegToRad(alpha_deg));
  std::vector<Vec2> out;
  for (const Vec2& p : shape) {
    const Vec2 q = scale * p;
    out.emplace_back(cx + c * q.x() - s * q.y(), cy - (s * q.x() + c * q.y()));
  }
  return out;
}

constexpr int kSubRows = 8;
const cv::Size kCanvas(480, 480);

cv::Mat SilhouetteImage(double alpha_deg, double scale = 1.0, int sub_rows = kSubRows) {
  return Rasterise(Place(Silhouette(), alpha_deg, scale, 240.3, 239.7), kCanvas, sub_rows);
}

// Angles that land the outline on different pixel phases.
const std::vector<double> kAngles = {7, 17, 45, 103, 200, 311};

// A filled ellipse (pixel centres inside), major semi-axis a along alpha
// (counter-clockwise as seen in the image), minor semi-axis b.
cv::Mat Ellipse(cv::Size size, Vec2 centre, double a, double b, double alpha_deg) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  const double c = std::cos(DegToRad(alpha_deg)), s = std::sin(DegToRad(alpha_deg));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double dx = x - centre.x(), dv = centre.y() - y;  // v up
      const double along = c * dx + s * dv, across = -s * dx + c * dv;
      if ((along / a) * (along / a) + (across / b) * (across / b) <= 1) mask.at<uint8_t>(y, x) = 1;
    }
  }
  return mask;
}

cv::Mat Disk(cv::Size size, Vec2 centre, double radius) {
  return Ellipse(size, centre, radius, radius, 0);
}

// |a - b| <= tol * |b|, with the relative error in the failure message.
::testing::AssertionResult RelNear(double a, double b, double tol) {
  const double rel = std::abs(a - b) / std::abs(b);
  if (rel <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a << " vs " << b << ": relative error " << rel << " > " << tol;
}

double MaxRelativeChange(const std::vector<double>& v, const std::vector<double>& ref,
                         const std::vector<size_t>& skip = {}) {
  double worst = 0;
  for (size_t j = 0; j < v.size(); ++j) {
    if (std::find(skip.begin(), skip.end(), j) != skip.end()) continue;
    worst = std::max(worst, std::abs(v[j] - ref[j]) / std::abs(ref[j]));
  }
  return worst;
}

std::vector<double> HuVector(const cv::Mat& image, PixelWeight weight) {
  const std::array<double, 7> h = HuInvariants(ComputeMoments(image, weight));
  return {h.begin(), h.end()};
}

// A mask with several blobs of different "on" values, width not a multiple of
// 8 (the scan's tail), objects touching the borders.
cv::Mat Scene(bool grey) {
  cv::Mat img = cv::Mat::zeros(479, 637, CV_8UC1);
  cv::ellipse(img, cv::Point(200, 150), cv::Size(90, 40), 25, 0, 360, cv::Scalar(grey ? 180 : 255),
              cv::FILLED);
  const std::vector<cv::Point> tri = {{400, 300}, {636, 420}, {450, 478}};
  cv::fillConvexPoly(img, tri, cv::Scalar(grey ? 77 : 1));
  cv::rectangle(img, cv::Rect(0, 0, 13, 7), cv::Scalar(grey ? 3 : 9), cv::FILLED);
  cv::circle(img, cv::Point(500, 60), 30, cv::Scalar(grey ? 255 : 200), cv::FILLED);
  return img;
}

// ---------------------------------------------------------------- moments

TEST(MomentsTest, RawCentralAndNormalisedMatchOpenCv) {
  for (const bool grey : {false, true}) {
    SCOPED_TRACE(grey ? "grey" : "binary");
    const cv::Mat img = Scene(grey);
    const Moments m = ComputeMoments(img, grey ? PixelWeight::kGrey : PixelWeight::kBinary);
    const cv::Moments cv = cv::moments(img, !grey);
    const double ours[] = {m.m00,  m.m10,   m.m01,   m.m20,   m.m11,   m.m02,   m.m30,   m.m21,
                           m.m12,  m.m03,   m.mu20,  m.mu11,  m.mu02,  m.mu30,  m.mu21,  m.mu12,
                           m.mu03, m.eta20, m.eta11, m.eta02, m.eta30, m.eta21, m.eta12, m.eta03};
    const double theirs[] = {cv.m00,  cv.m10,  cv.m01,  cv.m20,  cv.m11,  cv.m02,
                             cv.m30,  cv.m21,  cv.m12,  cv.m03,  cv.mu20, cv.mu11,
                             cv.mu02, cv.mu30, cv.mu21, cv.mu12, cv.mu03, cv.nu20,
                             cv.nu11, cv.nu02, cv.nu30, cv.nu21, cv.nu12, cv.nu03};
    for (size_t i = 0; i < std::size(ours); ++i) {
      EXPECT_TRUE(RelNear(ours[i], theirs[i], 1e-9)) << "entry " << i;
    }
    EXPECT_TRUE(RelNear(m.centroid_px.x(), cv.m10 / cv.m00, 1e-12));
    EXPECT_TRUE(RelNear(m.centroid_px.y(), cv.m01 / cv.m00, 1e-12));
  }
}

TEST(MomentsTest, RawMomentsAreExactIntegers) {
  const Moments m = ComputeMoments(Scene(true), PixelWeight::kGrey);
  for (const double v : {m.m00, m.m10, m.m01, m.m20, m.m11, m.m02, m.m30, m.m21, m.m12, m.m03}) {
    EXPECT_EQ(v, std::floor(v));
  }
}

TEST(MomentsTest, RoiViewAndSupport) {
  const cv::Mat img = Scene(false);
  const cv::Rect roi(101, 37, 333, 250);  // a non-continuous view
  cv::Rect support;
  const Moments view = ComputeMoments(img(roi), PixelWeight::kBinary, &support);
  const Moments copy = ComputeMoments(img(roi).clone());
  EXPECT_EQ(view.m00, copy.m00);
  EXPECT_EQ(view.m21, copy.m21);
  EXPECT_EQ(support, cv::boundingRect(img(roi)));
  ComputeMoments(img, PixelWeight::kBinary, &support);
  EXPECT_EQ(support, cv::Rect(0, 0, 637, 479));
  const cv::Mat grey = Scene(true);
  ComputeMoments(grey(roi), PixelWeight::kGrey, &support);
  EXPECT_EQ(support, cv::boundingRect(grey(roi)));
}

TEST(MomentsTest, EmptySinglePixelAndWrongType) {
  cv::Rect support(1, 2, 3, 4);
  const Moments empty =
      ComputeMoments(cv::Mat::zeros(40, 30, CV_8UC1), PixelWeight::kBinary, &support);
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.m00, 0);
  EXPECT_EQ(empty.mu20, 0);
  EXPECT_EQ(empty.eta30, 0);
  EXPECT_EQ(empty.centroid_px, Vec2::Zero());
  EXPECT_TRUE(support.empty());
  for (const double h : HuInvariants(empty)) EXPECT_EQ(h, 0);
  EXPECT_EQ(PrincipalAxisAngleRad(empty), 0);
  EXPECT_EQ(ScaleRatio(ComputeMoments(Scene(false)), empty), 0);

  cv::Mat one = cv::Mat::zeros(40, 30, CV_8UC1);
  one.at<uint8_t>(7, 5) = 255;
  const Moments m1 = ComputeMoments(one, PixelWeight::kBinary, &support);
  EXPECT_EQ(m1.m00, 1);
  EXPECT_EQ(m1.centroid_px, Vec2(5, 7));
  EXPECT_EQ(m1.m21, 25 * 7);
  EXPECT_EQ(m1.mu20, 0);
  EXPECT_EQ(m1.mu03, 0);
  EXPECT_EQ(support, cv::Rect(5, 7, 1, 1));
  for (const double h : HuInvariants(m1)) EXPECT_EQ(h, 0);
  EXPECT_EQ(PrincipalAxisAngleRad(m1), 0);

  EXPECT_TRUE(ComputeMoments(cv::Mat()).empty());
  EXPECT_TRUE(ComputeMoments(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(9))).empty());
  EXPECT_TRUE(ComputeMoments(cv::Mat(10, 10, CV_32F, cv::Scalar(1))).empty());
}

TEST(MomentsTest, ScaleRatioIsTheAreaRatio) {
  const Moments big = ComputeMoments(Disk({200, 200}, {100, 100}, 40));
  const Moments small = ComputeMoments(Disk({200, 200}, {100, 100}, 20));
  EXPECT_DOUBLE_EQ(ScaleRatio(big, small), big.m00 / small.m00);
  EXPECT_NEAR(ScaleRatio(big, small), 4.0, 0.02);
}

// ---------------------------------------------------------------- Hu

TEST(HuTest, MatchesOpenCv) {
  for (const bool grey : {false, true}) {
    const cv::Mat img = Scene(grey);
    const std::array<double, 7> ours =
        HuInvariants(ComputeMoments(img, grey ? PixelWeight::kGrey : PixelWeight::kBinary));
    double theirs[7];
    cv::HuMoments(cv::moments(img, !grey), theirs);
    for (int i = 0; i < 7; ++i) EXPECT_TRUE(RelNear(ours[i], theirs[i], 1e-9)) << "h" << i + 1;
  }
}

// Quarter turns permute the pixel grid exactly: only rounding remains.
TEST(HuTest, QuarterTurnsAreExact) {
  const cv::Mat img = SilhouetteImage(13, 0.5, 0)(cv::Rect(90, 110, 301, 251));
  const std::vector<double> ref = HuVector(img, PixelWeight::kBinary);
  for (const cv::RotateFlags turn :
       {cv::ROTATE_90_COUNTERCLOCKWISE, cv::ROTATE_180, cv::ROTATE_90_CLOCKWISE}) {
    cv::Mat turned;
    cv::rotate(img, turned, turn);
    EXPECT_LT(MaxRelativeChange(HuVector(turned, PixelWeight::kBinary), ref), 1e-9);
  }
  // A reflection keeps h1..h6 and flips h7.
  cv::Mat mirrored;
  cv::flip(img, mirrored, 1);
  const std::vector<double> h = HuVector(mirrored, PixelWeight::kBinary);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(RelNear(h[i], ref[i], 1e-9)) << "h" << i + 1;
  EXPECT_TRUE(RelNear(h[6], -ref[6], 1e-9));
}

// Arbitrary angles on the area-sampled silhouette: measured worst 8.9e-4
// (h5, a product of four third-order moments). On the binary mask the
// second-order h1 stays within 5e-4 but h2..h7 move by up to 7 %, so only h1
// is held to a tight bound there.
TEST(HuTest, InvariantUnderArbitraryRotation) {
  const std::vector<double> ref = HuVector(SilhouetteImage(0), PixelWeight::kGrey);
  const std::vector<double> ref_bin = HuVector(SilhouetteImage(0, 1, 0), PixelWeight::kBinary);
  for (const double angle : kAngles) {
    SCOPED_TRACE(angle);
    EXPECT_LT(MaxRelativeChange(HuVector(SilhouetteImage(angle), PixelWeight::kGrey), ref), 2e-3);
    const std::vector<double> bin = HuVector(SilhouetteImage(angle, 1, 0), PixelWeight::kBinary);
    EXPECT_TRUE(RelNear(bin[0], ref_bin[0], 1e-3));
    EXPECT_LT(MaxRelativeChange(bin, ref_bin), 0.15);
  }
}

// Half, three-quarter and 1.25 size, area-sampled: measured worst 7.1e-4.
TEST(HuTest, InvariantUnderScale) {
  const std::vector<double> ref = HuVector(SilhouetteImage(0), PixelWeight::kGrey);
  for (const double scale : {0.5, 0.75, 1.25}) {
    SCOPED_TRACE(scale);
    EXPECT_LT(MaxRelativeChange(HuVector(SilhouetteImage(0, scale), PixelWeight::kGrey), ref),
              2e-3);
  }
}

// ---------------------------------------------------------------- tilt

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

// ---------------------------------------------------------------- CRM

TEST(ComplexRadialTest, IndicesAndOptions) {
  const std::vector<ComplexMomentIndex> idx = ComplexRadialIndices(4);
  const std::vector<std::pair<int, int>> expected = {{1, 1}, {2, 0}, {2, 1}, {3, 0},
                                                     {2, 2}, {3, 1}, {4, 0}};
  ASSERT_EQ(idx.size(), expected.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    EXPECT_EQ(idx[k].p, expected[k].first);
    EXPECT_EQ(idx[k].q, expected[k].second);
  }
  EXPECT_TRUE(ComplexRadialOptions{}.Validate().ok());
  EXPECT_FALSE(ComplexRadialOptions{1}.Validate().ok());
  EXPECT_FALSE(ComplexRadialOptions{11}.Validate().ok());
  EXPECT_TRUE(ComplexRadialInvariants(Scene(false), ComplexRadialOptions{1}).empty());
}

TEST(ComplexRadialTest, OrdersTwoAndThreeAreHus) {
  const cv::Mat img = SilhouetteImage(21, 0.7, 0);
  const std::array<double, 7> h = HuInvariants(ComputeMoments(img));
  const std::vector<double> c = ComplexRadialInvariants(img, {});
  EXPECT_TRUE(RelNear(c[0], h[0], 1e-9));         // |C11| = h1
  EXPECT_TRUE(RelNear(c[1] * c[1], h[1], 1e-9));  // |C20|^2 = h2
  EXPECT_TRUE(RelNear(c[2] * c[2], h[3], 1e-9));  // |C21|^2 = h4
  EXPECT_TRUE(RelNear(c[3] * c[3], h[2], 1e-9));  // |C30|^2 = h3
}

// arg(C20) / 2 is the principal-axis tilt: the same y-up convention.
TEST(ComplexRadialTest, PhaseOfC20IsTwiceTheTilt) {
  for (const double angle : {-75.0, -30.0, 10.0, 60.0, 85.0}) {
    const cv::Mat mask = Ellipse({300, 300}, {150.2, 149.7}, 100, 40, angle);
    const std::vector<std::complex<double>> c = ComplexRadialMoments(mask, {});
    EXPECT_NEAR(0.5 * std::arg(c[1]), PrincipalAxisAngleRad(ComputeMoments(mask)), 1e-9);
  }
}

// An N x N square has closed-form discrete moments: sum over the N offsets
// x_i = i - (N - 1)/2 of x^2 is N (N^2 - 1) / 12, of x^4 N (N^2 - 1)(3 N^2 - 7) / 240.
TEST(ComplexRadialTest, SquareKnownAnswer) {
  const int n = 120;
  cv::Mat mask = cv::Mat::zeros(200, 200, CV_8UC1);
  mask(cv::Rect(31, 47, n, n)).setTo(255);
  const double s2 = n * (n * n - 1.0) / 12, s4 = n * (n * n - 1.0) * (3.0 * n * n - 7) / 240;
  const double m00 = n * n;
  const std::vector<std::complex<double>> c = ComplexRadialMoments(mask, {});
  EXPECT_TRUE(RelNear(c[0].real(), 2 * n * s2 / std::pow(m00, 2), 1e-12));                  // C11
  EXPECT_TRUE(RelNear(c[4].real(), (2 * n * s4 + 2 * s2 * s2) / std::pow(m00, 3), 1e-12));  // C22
  EXPECT_TRUE(RelNear(c[6].real(), (2 * n * s4 - 6 * s2 * s2) / std::pow(m00, 3), 1e-12));  // C40
  EXPECT_NEAR(c[6].real(), -1.0 / 60, 1e-4);  // the continuous square's value
  for (const int k : {1, 2, 3, 5}) EXPECT_LT(std::abs(c[k]), 1e-12) << "entry " << k;
  EXPECT_LT(std::abs(c[6].imag()), 1e-12);
}

// Area-sampled silhouette: measured worst 1.1e-4 for rotation, 2.1e-4 for
// scale.
TEST(ComplexRadialTest, InvariantUnderRotationAndScale) {
  const std::vector<double> ref =
      ComplexRadialInvariants(SilhouetteImage(0), {}, PixelWeight::kGrey);
  for (const double angle : kAngles) {
    SCOPED_TRACE(angle);
    EXPECT_LT(MaxRelativeChange(
                  ComplexRadialInvariants(SilhouetteImage(angle), {}, PixelWeight::kGrey), ref),
              1e-3);
  }
  for (const double scale : {0.5, 0.75, 1.25}) {
    SCOPED_TRACE(scale);
    EXPECT_LT(MaxRelativeChange(
                  ComplexRadialInvariants(SilhouetteImage(0, scale), {}, PixelWeight::kGrey), ref),
              1e-3);
  }
}

TEST(ComplexRadialTest, EmptyAndSinglePixel) {
  const cv::Mat empty = cv::Mat::zeros(20, 20, CV_8UC1);
  cv::Mat one = empty.clone();
  one.at<uint8_t>(3, 4) = 1;
  for (const cv::Mat& img : {empty, one}) {
    const std::vector<double> c = ComplexRadialInvariants(img, {});
    ASSERT_EQ(c.size(), 7u);
    for (const double v : c) EXPECT_EQ(v, 0);
  }
}

// ---------------------------------------------------------------- Zernike

TEST(ZernikeTest, IndicesOrderAndCount) {
  const std::vector<ZernikeIndex> idx = ZernikeIndices(10);
  ASSERT_EQ(idx.size(), 36u);
  EXPECT_EQ(idx[0].n, 0);
  EXPECT_EQ(idx[1].n, 1);
  EXPECT_EQ(idx[1].l, 1);
  EXPECT_EQ(idx[2].n, 2);
  EXPECT_EQ(idx[2].l, 0);
  EXPECT_EQ(idx[3].l, 2);
  EXPECT_EQ(idx.back().n, 10);
  EXPECT_EQ(idx.back().l, 10);
  for (size_t k = 1; k < idx.size(); ++k) {
    EXPECT_TRUE(idx[k].n > idx[k - 1].n || idx[k].l > idx[k - 1].l);
    EXPECT_EQ((idx[k].n - idx[k].l) % 2, 0);
  }
  EXPECT_EQ(ZernikeIndices(0).size(), 1u);
}

TEST(ZernikeTest, OptionsValidate) {
  EXPECT_TRUE(ZernikeOptions{}.Validate().ok());
  ZernikeOptions o;
  o.max_order = 21;
  EXPECT_FALSE(o.Validate().ok());
  o = {};
  o.radius_scale = 0.9;
  EXPECT_FALSE(o.Validate().ok());
  o = {};
  o.grid_size = 63;
  EXPECT_FALSE(o.Validate().ok());
  o.grid_size = 4;
  EXPECT_FALSE(o.Validate().ok());
  o.grid_size = 64;
  EXPECT_TRUE(o.Validate().ok());
  EXPECT_FALSE(ZernikeBasis::Create(ZernikeOptions{-1}).ok());
  EXPECT_TRUE(ZernikeMagnitudes(Scene(false), ZernikeOptions{-1}).empty());
  MomentVectorOptions mv;
  mv.zernike.radius_scale = 0;
  EXPECT_FALSE(mv.Validate().ok());
  EXPECT_TRUE(MomentVector(Scene(false), MomentKind::kZernike, mv).empty());
}

TEST(ZernikeTest, RadialPolynomialsKnownForms) {
  for (const double r : {0.0, 0.3, 0.71, 1.0}) {
    EXPECT_DOUBLE_EQ(ZernikeRadial(0, 0, r), 1);
    EXPECT_DOUBLE_EQ(ZernikeRadial(1, 1, r), r);
    EXPECT_NEAR(ZernikeRadial(2, 0, r), 2 * r * r - 1, 1e-15);
    EXPECT_NEAR(ZernikeRadial(3, 1, r), 3 * std::pow(r, 3) - 2 * r, 1e-15);
    EXPECT_NEAR(ZernikeRadial(4, 0, r), 6 * std::pow(r, 4) - 6 * r * r + 1, 1e-15);
    EXPECT_NEAR(ZernikeRadial(4, 2, r), 4 * std::pow(r, 4) - 3 * r * r, 1e-15);
    EXPECT_NEAR(ZernikeRadial(5, 1, r), 10 * std::pow(r, 5) - 12 * std::pow(r, 3) + 3 * r, 1e-14);
    EXPECT_NEAR(ZernikeRadial(6, 0, r), 20 * std::pow(r, 6) - 30 * std::pow(r, 4) + 12 * r * r - 1,
                1e-14);
    EXPECT_NEAR(ZernikeRadial(10, 10, r), std::pow(r, 10), 1e-15);
  }
  for (const ZernikeIndex& i : ZernikeIndices(20)) {
    EXPECT_NEAR(ZernikeRadial(i.n, i.l, 1.0), 1.0, 1e-9) << i.n << "," << i.l;
  }
}

// The definition evaluated pixel by pixel with atan2, against the library's
// complex-moment accumulation: checks the coefficients, the conjugate and the
// y-up angle.
TEST(ZernikeTest, MatchesTheDefinitionPixelByPixel) {
  const cv::Mat mask = SilhouetteImage(33, 0.4, 0);
  const ZernikeOptions options;
  const std::vector<std::complex<double>> z = ZernikeBasis::Create(options)->ComplexMoments(mask);
  const Moments m = ComputeMoments(mask);
  const double r = ZernikeRadiusPx(m, options.radius_scale);
  const std::vector<ZernikeIndex> idx = ZernikeIndices(options.max_order);
  for (size_t k = 0; k < idx.size(); ++k) {
    std::complex<double> sum = 0;
    for (int y = 0; y < mask.rows; ++y) {
      for (int x = 0; x < mask.cols; ++x) {
        if (mask.at<uint8_t>(y, x) == 0) continue;
        const double u = (x - m.centroid_px.x()) / r, v = (m.centroid_px.y() - y) / r;
        const double rho = std::hypot(u, v);
        if (rho > 1) continue;
        sum +=
            ZernikeRadial(idx[k].n, idx[k].l, rho) * std::polar(1.0, -idx[k].l * std::atan2(v, u));
      }
    }
    sum *= (idx[k].n + 1) / (kPi * r * r);
    EXPECT_LT(std::abs(z[k] - sum), 1e-10 * z[0].real()) << idx[k].n << "," << idx[k].l;
  }
}

// Z00 = (1/pi) sum f dA = (pixels inside the unit disk) / (pi R^2). With
// R = k r_g and the whole object inside that is 1 / (pi k^2 h1): 2/k^2 for a
// disk (the continuous disk has r_g^2 = r^2/2), exactly 1 when the unit disk
// is the object (k = sqrt(2)); for k < sqrt(2) the unit disk lies inside the
// object, which fills it: again 1.
TEST(ZernikeTest, Z00Normalisation) {
  const cv::Mat disk = Disk({400, 400}, {200, 200}, 100);
  const Moments m = ComputeMoments(disk);
  for (const double k : {1.0, std::sqrt(2.0), 2.5}) {
    SCOPED_TRACE(k);
    const double r = ZernikeRadiusPx(m, k);
    int inside = 0;  // object pixels within the mapping disk
    for (int y = 0; y < disk.rows; ++y) {
      for (int x = 0; x < disk.cols; ++x) {
        inside += disk.at<uint8_t>(y, x) != 0 &&
                  std::hypot(x - m.centroid_px.x(), y - m.centroid_px.y()) <= r;
      }
    }
    ZernikeOptions o;
    o.radius_scale = k;
    const double z00 = ZernikeBasis::Create(o)->ComplexMoments(disk)[0].real();
    EXPECT_TRUE(RelNear(z00, inside / (kPi * r * r), 1e-12));
    EXPECT_TRUE(RelNear(z00, std::min(1.0, 2 / (k * k)), 1e-3));
    if (inside == m.m00) {
      EXPECT_TRUE(RelNear(z00, 1 / (kPi * k * k * HuInvariants(m)[0]), 1e-12));
    }
  }
}

// A digital disk centred on a pixel centre or corner keeps the grid's 4-fold
// symmetry, so every Z_nl with l not a multiple of 4 vanishes; with l a
// multiple of 4 they do not (at k = 2.5 the disk does not fill the unit disk).
TEST(ZernikeTest, CentredDiskHasOnlyMultiplesOfFour) {
  for (const Vec2& centre : {Vec2(150, 150), Vec2(150.5, 150.5)}) {
    const cv::Mat disk = Disk({301, 301}, centre, 93.7);
    for (const int grid : {0, 64}) {
      SCOPED_TRACE(grid);
      ZernikeOptions o;
      o.grid_size = grid;
      const StatusOr<ZernikeBasis> basis = ZernikeBasis::Create(o);
      const std::vector<double> z = basis->Magnitudes(disk);
      for (size_t k = 0; k < z.size(); ++k) {
        const ZernikeIndex i = basis->indices()[k];
        if (i.l % 4 != 0) {
          EXPECT_LT(z[k], 1e-9 * z[0]) << i.n << "," << i.l;
        } else if (i.l == 0) {
          EXPECT_GT(z[k], 1e-3 * z[0]) << i.n << "," << i.l;
        }
      }
    }
  }
}

std::vector<double> ZernikeOf(const cv::Mat& image, int grid, PixelWeight weight) {
  ZernikeOptions o;
  o.grid_size = grid;
  return ZernikeMagnitudes(image, o, weight);
}

// The 1e-3: every |Z_nl| up to order 10 (Z11 is 0 by construction)
// of the area-sampled silhouette at six angles; measured worst 2.6e-4. On the
// binary mask the change stays within 5e-3 of Z00 (measured 2.7e-3); with the
// 64 x 64 grid, whose ~4.6 px cells add their own resampling error, within
// 1e-2 relative (measured 3.0e-3).
TEST(ZernikeTest, MagnitudesInvariantUnderRotation) {
  const std::vector<size_t> skip_z11 = {1};
  const std::vector<double> ref = ZernikeOf(SilhouetteImage(0), 0, PixelWeight::kGrey);
  const std::vector<double> ref_grid = ZernikeOf(SilhouetteImage(0), 64, PixelWeight::kGrey);
  const std::vector<double> ref_bin = ZernikeOf(SilhouetteImage(0, 1, 0), 0, PixelWeight::kBinary);
  for (const double angle : kAngles) {
    SCOPED_TRACE(angle);
    const cv::Mat grey = SilhouetteImage(angle);
    EXPECT_LT(MaxRelativeChange(ZernikeOf(grey, 0, PixelWeight::kGrey), ref, skip_z11), 1e-3);
    EXPECT_LT(MaxRelativeChange(ZernikeOf(grey, 64, PixelWeight::kGrey), ref_grid, skip_z11), 1e-2);
    const std::vector<double> bin =
        ZernikeOf(SilhouetteImage(angle, 1, 0), 0, PixelWeight::kBinary);
    for (size_t k = 0; k < bin.size(); ++k) EXPECT_NEAR(bin[k], ref_bin[k], 5e-3 * ref_bin[0]);
  }
}

// Rotating by alpha multiplies Z_nl by e^(-i l alpha) (theta counter-clockwise
// in the image).
TEST(ZernikeTest, PhaseTurnsWithTheObject) {
  const StatusOr<ZernikeBasis> basis = ZernikeBasis::Create({});
  const std::vector<std::complex<double>> ref =
      basis->ComplexMoments(SilhouetteImage(0), PixelWeight::kGrey);
  const double alpha = DegToRad(17);
  const std::vector<std::complex<double>> turned =
      basis->ComplexMoments(SilhouetteImage(17), PixelWeight::kGrey);
  for (size_t k = 0; k < ref.size(); ++k) {
    const ZernikeIndex i = basis->indices()[k];
    if (i.l == 0 || i.n == 1) continue;
    const std::complex<double> expected = ref[k] * std::polar(1.0, -i.l * alpha);
    EXPECT_LT(std::abs(turned[k] - expected), 2e-3 * std::abs(ref[k])) << i.n << "," << i.l;
  }
}

// Measured worst 7.4e-4 (at half size, where the outline is 150 px).
TEST(ZernikeTest, MagnitudesInvariantUnderScale) {
  const std::vector<double> ref = ZernikeOf(SilhouetteImage(0), 0, PixelWeight::kGrey);
  for (const double scale : {0.5, 0.75, 1.25}) {
    SCOPED_TRACE(scale);
    EXPECT_LT(
        MaxRelativeChange(ZernikeOf(SilhouetteImage(0, scale), 0, PixelWeight::kGrey), ref, {1}),
        2e-3);
  }
}

TEST(ZernikeTest, QuarterTurnIsExact) {
  const cv::Mat img = SilhouetteImage(13, 0.5, 0)(cv::Rect(90, 110, 301, 251));
  cv::Mat turned;
  cv::rotate(img, turned, cv::ROTATE_90_CLOCKWISE);
  const std::vector<double> a = ZernikeOf(img, 0, PixelWeight::kBinary);
  const std::vector<double> b = ZernikeOf(turned, 0, PixelWeight::kBinary);
  EXPECT_LT(MaxRelativeChange(b, a, {1}), 1e-9);
}

// The grid sums V*_nl at the cell centres against the bilinear splat, i.e.
// each pixel sees the bilinear interpolant of V*_nl between cell centres:
// a bias of order h^2 |V''| (h = 2/N in unit-disk units) that grows with n.
// Measured worst 1.3e-2 of Z00 at N = 64 (Z_10,4), 3.4e-3 at N = 128.
TEST(ZernikeTest, GridAgreesWithDirectToOrderHSquared) {
  const cv::Mat grey = SilhouetteImage(29);
  const std::vector<double> direct = ZernikeOf(grey, 0, PixelWeight::kGrey);
  const std::vector<double> grid64 = ZernikeOf(grey, 64, PixelWeight::kGrey);
  const std::vector<double> grid128 = ZernikeOf(grey, 128, PixelWeight::kGrey);
  for (size_t k = 0; k < direct.size(); ++k) {
    EXPECT_NEAR(grid64[k], direct[k], 2e-2 * direct[0]) << k;
    EXPECT_NEAR(grid128[k], direct[k], 5e-3 * direct[0]) << k;
  }
  ZernikeOptions o;
  o.grid_size = 64;
  const StatusOr<ZernikeBasis> basis = ZernikeBasis::Create(o);
  // Cell (10, 40): centre u = 81/64 - 1, v = 1 - 21/64.
  const double u = 81.0 / 64 - 1, v = 1 - 21.0 / 64;
  const size_t k42 = 7;  // (4, 2)
  ASSERT_EQ(basis->indices()[k42].n, 4);
  ASSERT_EQ(basis->indices()[k42].l, 2);
  const std::complex<double> expected =
      ZernikeRadial(4, 2, std::hypot(u, v)) * std::polar(1.0, -2 * std::atan2(v, u));
  EXPECT_LT(std::abs(basis->GridValue(k42, 10, 40) - expected), 1e-12);
  EXPECT_EQ(basis->GridValue(k42, 0, 0), std::complex<double>(0));  // outside the disk
}

TEST(ZernikeTest, EmptyAndSinglePixelGiveZeros) {
  const cv::Mat empty = cv::Mat::zeros(20, 20, CV_8UC1);
  cv::Mat one = empty.clone();
  one.at<uint8_t>(3, 4) = 1;
  for (const int grid : {0, 64}) {
    for (const cv::Mat& img : {empty, one}) {
      const std::vector<double> z = ZernikeOf(img, grid, PixelWeight::kBinary);
      ASSERT_EQ(z.size(), 36u);
      for (const double v : z) EXPECT_EQ(v, 0);
    }
  }
  EXPECT_EQ(ZernikeRadiusPx(ComputeMoments(one), 2.5), 0);
}

// ---------------------------------------------------------------- vector

TEST(MomentVectorTest, KindsAndLengths) {
  const cv::Mat mask = SilhouetteImage(5, 0.4, 0);
  const MomentVectorOptions options;
  ASSERT_TRUE(options.Validate().ok());
  const std::vector<double> hu = MomentVector(mask, MomentKind::kHu, options);
  const std::array<double, 7> h = HuInvariants(ComputeMoments(mask));
  ASSERT_EQ(hu.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(hu[i], h[i]);
  EXPECT_EQ(MomentVector(mask, MomentKind::kComplexRadial, options),
            ComplexRadialInvariants(mask, options.complex_radial));
  EXPECT_EQ(MomentVector(mask, MomentKind::kZernike, options),
            ZernikeMagnitudes(mask, options.zernike));
  EXPECT_EQ(MomentVector(mask, MomentKind::kZernike, options).size(), 36u);
  const cv::Mat empty = cv::Mat::zeros(10, 10, CV_8UC1);
  for (const MomentKind kind :
       {MomentKind::kHu, MomentKind::kComplexRadial, MomentKind::kZernike}) {
    const std::vector<double> v = MomentVector(empty, kind, options);
    EXPECT_FALSE(v.empty());
    for (const double x : v) EXPECT_EQ(x, 0);
  }
}

}  // namespace
}  // namespace uavtb::perception
