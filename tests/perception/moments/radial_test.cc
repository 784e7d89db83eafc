// Complex radial moments and invariants: indices and options, the link to
// Hu and the tilt, a square's closed form, rotation and scale invariance.
#include "uavtb/perception/moments/radial.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

#include "moments_test_util.h"
#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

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

}  // namespace
}  // namespace uavtb::perception
