// Raw, central and normalised moments against cv::moments, ROI views, empty
// and single-pixel images, the scale ratio, and MomentVector over all kinds.
#include "uavtb/perception/moments/moments.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "moments_test_util.h"
#include "uavtb/perception/moments/radial.h"
#include "uavtb/perception/moments/zernike.h"

namespace uavtb::perception {
namespace {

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
