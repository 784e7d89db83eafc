#include "uavtb/perception/stabilize/homography.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "uavtb/core/rng.h"

namespace uavtb::perception {
namespace {

// A perspective map of a 640 x 480 frame: rotation, scale, shear, shift and
// a visible projective part.
const cv::Matx33d kH(1.02, -0.05, 12.5, 0.04, 0.98, -7.25, 2.0e-5, -3.0e-5, 1.0);

cv::Point2d Map(const cv::Matx33d& H, const cv::Point2d& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

struct Correspondences {
  std::vector<cv::Point2d> src, dst;
};

Correspondences Points(int n, const cv::Matx33d& H, double noise_px, std::uint64_t seed) {
  Rng rng(seed, "test.homography");
  Correspondences c;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d p(rng.Uniform(0, 639), rng.Uniform(0, 479));
    const cv::Point2d q = Map(H, p);
    c.src.push_back(p);
    c.dst.emplace_back(q.x + rng.Normal(0, noise_px), q.y + rng.Normal(0, noise_px));
  }
  return c;
}

double MaxEntryGap(const cv::Matx33d& a, const cv::Matx33d& b) {
  double gap = 0;
  for (int k = 0; k < 9; ++k) gap = std::max(gap, std::abs(a.val[k] - b.val[k]));
  return gap;
}

TEST(NormalizedDltTest, IsExactOnNoiselessPoints) {
  for (int n : {4, 5, 12, 150}) {
    const Correspondences c = Points(n, kH, 0.0, 7 + n);
    const std::optional<cv::Matx33d> H = NormalizedDlt(c.src, c.dst);
    ASSERT_TRUE(H.has_value()) << n;
    EXPECT_DOUBLE_EQ((*H)(2, 2), 1.0);
    EXPECT_LT(MaxEntryGap(*H, kH), 1e-9) << n;
    EXPECT_LT(TransferRmsPx(*H, c.src, c.dst), 1e-9) << n;
  }
}

TEST(NormalizedDltTest, DegenerateInputIsNullopt) {
  const std::vector<cv::Point2d> three = {{0, 0}, {10, 0}, {0, 10}};
  EXPECT_FALSE(NormalizedDlt(three, three).has_value());
  std::vector<cv::Point2d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(10.0 * i, 5.0 * i);
  EXPECT_FALSE(NormalizedDlt(line, line).has_value());
  const std::vector<cv::Point2d> same(8, cv::Point2d(3, 4));
  EXPECT_FALSE(NormalizedDlt(same, same).has_value());
  const Correspondences c = Points(10, kH, 0.0, 3);
  const std::vector<cv::Point2d> shorter(c.dst.begin(), c.dst.end() - 1);
  EXPECT_FALSE(NormalizedDlt(c.src, shorter).has_value());
}

TEST(RefineHomographyLmTest, LowersTheTransferErrorOfTheDlt) {
  // Noise in the second image only: LM minimises the transfer error that
  // the DLT's algebraic error only approximates, so it does at least as
  // well, and about as well as the true map (sigma 0.7 px per axis).
  const Correspondences c = Points(150, kH, 0.7, 11);
  const std::optional<cv::Matx33d> dlt = NormalizedDlt(c.src, c.dst);
  ASSERT_TRUE(dlt.has_value());
  const std::optional<cv::Matx33d> lm = RefineHomographyLm(*dlt, c.src, c.dst);
  ASSERT_TRUE(lm.has_value());
  const double rms_lm = TransferRmsPx(*lm, c.src, c.dst);
  EXPECT_LE(rms_lm, TransferRmsPx(*dlt, c.src, c.dst) + 1e-12);
  EXPECT_LE(rms_lm, TransferRmsPx(kH, c.src, c.dst) + 1e-12);
  EXPECT_GT(rms_lm, 0.7);  // ~sqrt(2) 0.7 less the eight fitted degrees of freedom
  // From a start 5 px off it converges to the same minimum.
  const cv::Matx33d off = cv::Matx33d(1, 0, 5, 0, 1, -5, 0, 0, 1) * kH;
  const std::optional<cv::Matx33d> from_off = RefineHomographyLm(off, c.src, c.dst);
  ASSERT_TRUE(from_off.has_value());
  EXPECT_NEAR(TransferRmsPx(*from_off, c.src, c.dst), rms_lm, 1e-6);
}

TEST(RefineHomographyLmTest, KeepsAnExactFitExact) {
  const Correspondences c = Points(20, kH, 0.0, 5);
  const std::optional<cv::Matx33d> H = RefineHomographyLm(kH, c.src, c.dst);
  ASSERT_TRUE(H.has_value());
  EXPECT_LT(MaxEntryGap(*H, kH), 1e-9);
  const std::vector<cv::Point2d> src3(c.src.begin(), c.src.begin() + 3);
  const std::vector<cv::Point2d> dst3(c.dst.begin(), c.dst.begin() + 3);
  EXPECT_FALSE(RefineHomographyLm(kH, src3, dst3).has_value());
}

}  // namespace
}  // namespace uavtb::perception
