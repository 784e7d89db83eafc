// Hu's seven invariants: against cv::HuMoments, exact under quarter turns and
// a reflection, and within bounds under arbitrary rotation and scale.
#include <gtest/gtest.h>

#include <array>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "moments_test_util.h"
#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

std::vector<double> HuVector(const cv::Mat& image, PixelWeight weight) {
  const std::array<double, 7> h = HuInvariants(ComputeMoments(image, weight));
  return {h.begin(), h.end()};
}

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

}  // namespace
}  // namespace uavtb::perception
