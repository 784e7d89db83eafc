// Defocus: disk kernels against fspecial('disk'), flat images, step edges and
// radius zero.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <vector>

#include "inject_photometric_test_util.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/photometric.h"

namespace uavtb::render {
namespace {

// Reference kernels, computed by a throwaway Python script that mirrors
// fspecial.m's 'disk' case line by line in complex arithmetic like MATLAB
// (masks times out-of-domain square roots), independently of DiskKernel().
// One kernel row per line. 0.7 takes the branch for radii just past a
// half-integer.
// clang-format off
// fspecial('disk', 1): 3 x 3
constexpr double kDisk1[] = {
    0.0250785810238, 0.14534394743, 0.0250785810238,
    0.14534394743, 0.318309886184, 0.14534394743,
    0.0250785810238, 0.14534394743, 0.0250785810238,
};
// fspecial('disk', 2): 5 x 5
constexpr double kDisk2[] = {
    0, 0.0170159174816, 0.0381149714439, 0.0170159174816, 0,
    0.0170159174816, 0.0783813541604, 0.0795774715459, 0.0783813541604, 0.0170159174816,
    0.0381149714439, 0.0795774715459, 0.0795774715459, 0.0795774715459, 0.0381149714439,
    0.0170159174816, 0.0783813541604, 0.0795774715459, 0.0783813541604, 0.0170159174816,
    0, 0.0170159174816, 0.0381149714439, 0.0170159174816, 0,
};
// fspecial('disk', 3.5): 7 x 7
constexpr double kDisk3p5[] = {
    0, 0.00913767234949, 0.0218401930181, 0.0256741875236, 0.0218401930181, 0.00913767234949, 0,
    0.00913767234949, 0.0259515590911, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259515590911, 0.00913767234949,
    0.0218401930181, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0218401930181,
    0.0256741875236, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0256741875236,
    0.0218401930181, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0218401930181,
    0.00913767234949, 0.0259515590911, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259515590911, 0.00913767234949,
    0, 0.00913767234949, 0.0218401930181, 0.0256741875236, 0.0218401930181, 0.00913767234949, 0,
};
// fspecial('disk', 0.7): 3 x 3
constexpr double kDisk0p7[] = {
    0, 0.0876299182587, 0,
    0.0876299182587, 0.649480326965, 0.0876299182587,
    0, 0.0876299182587, 0,
};
// clang-format on

struct DiskCase {
  double radius;
  int side;
  const double* values;
};

TEST(DefocusTest, DiskKernelMatchesFspecialDisk) {
  const DiskCase cases[] = {{1, 3, kDisk1}, {2, 5, kDisk2}, {3.5, 7, kDisk3p5}, {0.7, 3, kDisk0p7}};
  for (const DiskCase& k : cases) {
    SCOPED_TRACE(::testing::Message() << "radius " << k.radius);
    const cv::Mat h = DiskKernel(k.radius);
    ASSERT_EQ(h.type(), CV_64F);
    ASSERT_EQ(h.size(), cv::Size(k.side, k.side));
    for (int r = 0; r < k.side; ++r) {
      for (int c = 0; c < k.side; ++c) {
        EXPECT_NEAR(h.at<double>(r, c), k.values[r * k.side + c], 1e-6) << r << ", " << c;
      }
    }
    EXPECT_NEAR(cv::sum(h)[0], 1.0, 1e-12);
  }
  for (const double radius : {0.0, 0.3, 0.5}) {
    const cv::Mat h = DiskKernel(radius);
    ASSERT_EQ(h.size(), cv::Size(1, 1)) << radius;
    EXPECT_EQ(h.at<double>(0, 0), 1.0);
  }
  EXPECT_EQ(DiskKernel(5).size(), cv::Size(11, 11));
}

TEST(DefocusTest, FlatImageIsUnchanged) {
  for (const double radius : {2.0, 3.5, 5.0}) {
    const auto injector = CreateDefocus({.radius = radius});
    const Frame in = FlatFrame(200);
    EXPECT_TRUE(SameImage(Apply(*injector, in), in.image)) << radius;
  }
}

TEST(DefocusTest, StepEdgeSpreadsOverTwiceTheRadius) {
  for (const int radius : {2, 5}) {
    SCOPED_TRACE(::testing::Message() << "radius " << radius);
    Frame in = FlatFrame(0, CV_8UC1);
    in.image.colRange(kWidth / 2, kWidth).setTo(200);  // dark | bright between 319 and 320
    const auto injector = CreateDefocus({.radius = static_cast<double>(radius)});
    const cv::Mat out = Apply(*injector, in);
    const uchar* row = out.ptr<uchar>(kHeight / 2);
    int partial = 0;
    for (int c = 0; c < kWidth; ++c) {
      if (row[c] > 0 && row[c] < 200) ++partial;
      if (c > 0) {
        EXPECT_GE(row[c], row[c - 1]) << c;
      }
    }
    EXPECT_EQ(partial, 2 * radius);
    EXPECT_EQ(row[kWidth / 2 - radius - 1], 0);
    EXPECT_GT(row[kWidth / 2 - radius], 0);
    EXPECT_LT(row[kWidth / 2 + radius - 1], 200);
    EXPECT_EQ(row[kWidth / 2 + radius], 200);
    // The disc is symmetric: the edge profile is odd about the step.
    for (int k = 0; k < radius; ++k) {
      EXPECT_NEAR(row[kWidth / 2 - 1 - k] + row[kWidth / 2 + k], 200, 1) << k;
    }
    // Borders are replicated, not zero-padded: the bright side stays bright.
    EXPECT_EQ(out.at<uchar>(0, kWidth - 1), 200);
  }
}

TEST(DefocusTest, RadiusZeroIsIdentityAndIsRecorded) {
  Frame in = FlatFrame(0);
  in.image(cv::Rect(100, 100, 3, 3)).setTo(cv::Scalar::all(255));
  std::vector<InjectionRecord> record;
  const auto injector = CreateDefocus({.radius = 0});
  EXPECT_TRUE(SameImage(ApplyTo(*injector, in, &record).image, in.image));
  const auto blur = CreateDefocus({});
  EXPECT_FALSE(SameImage(ApplyTo(*blur, in, &record).image, in.image));
  const std::vector<InjectionRecord> expected = {{"defocus", {{"radius", 0}}},
                                                 {"defocus", {{"radius", 2}}}};
  EXPECT_EQ(record, expected);
}

}  // namespace
}  // namespace uavtb::render
