// Zernike moments: indices, options and radial polynomials, the definition
// pixel by pixel, normalisation and symmetry, rotation and scale invariance,
// the look-up grid against the direct sum, and empty images.
#include "uavtb/perception/moments/zernike.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <opencv2/core.hpp>
#include <vector>

#include "moments_test_util.h"
#include "uavtb/core/frames.h"
#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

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

}  // namespace
}  // namespace uavtb::perception
