// The DM642 Zernike magnitudes (n <= 12, Q15) against the float basis with
// the same grid (moments/zernike.h, grid_size 64, radius_scale 2.5) on
// rendered leader silhouettes: within 2e-3 absolute.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "support/leader_shapes.h"
#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/perception/moments/zernike.h"

namespace uavtb::perception {
namespace {

class Dm642Zernike : public ::testing::Test {
 protected:
  void SetUp() override {
    tables_ = std::make_unique<dm642_zernike_tables>();
    ASSERT_EQ(dm642_zernike_build_tables(tables_.get()), 0);
    ZernikeOptions options;
    options.max_order = DM642_ZERNIKE_MAX_ORDER;
    options.grid_size = DM642_ZERNIKE_GRID;
    auto basis = ZernikeBasis::Create(options);
    ASSERT_TRUE(basis.ok());
    basis_ = std::make_unique<ZernikeBasis>(*basis);
  }

  // Largest |fixed - float| over the 49 magnitudes of the region.
  double WorstDifference(const cv::Mat& region) {
    int32_t q15[DM642_ZERNIKE_MOMENTS];
    EXPECT_EQ(
        dm642_zernike_magnitudes_q15(region.ptr(), static_cast<int32_t>(region.step), region.cols,
                                     region.rows, tables_.get(), grid_.data(), q15),
        0);
    const std::vector<double> want = basis_->Magnitudes(region);
    double worst = 0;
    for (int j = 0; j < DM642_ZERNIKE_MOMENTS; ++j) {
      worst = std::max(worst, std::abs(q15[j] / 32768.0 - want[j]));
    }
    EXPECT_GT(want[0], 0.05);  // a real silhouette: Z_00 is m00 / (pi R^2)
    return worst;
  }

  std::unique_ptr<dm642_zernike_tables> tables_;
  std::unique_ptr<ZernikeBasis> basis_;
  std::vector<uint32_t> grid_ = std::vector<uint32_t>(DM642_ZERNIKE_GRID * DM642_ZERNIKE_GRID);
};

TEST_F(Dm642Zernike, TablesHoldOneQuadrantAndFitL2) {
  EXPECT_EQ(tables_->cells, DM642_ZERNIKE_QUADRANT_CELLS);
  const std::size_t bytes = sizeof(dm642_zernike_tables) + grid_.size() * sizeof(uint32_t);
  EXPECT_LT(bytes, 256u * 1024u) << bytes;
  // V*_00 = 1 everywhere, clamped to the largest Q15.
  EXPECT_EQ(tables_->re[0][0], 32767);
  EXPECT_EQ(tables_->im[0][0], 0);
}

TEST_F(Dm642Zernike, WithinTwoThousandthsOfFloatOnRenderedSilhouettes) {
  double worst = 0;
  for (double yaw : {0.0, 30.0, 75.0, 140.0}) {
    for (double roll : {-30.0, 0.0, 20.0}) {
      for (double px_per_unit : {60.0, 120.0, 200.0}) {
        const cv::Mat mask = test::ProjectAirframe({10, yaw, roll}, 256, px_per_unit);
        const double d = WorstDifference(mask);
        EXPECT_LE(d, 2e-3) << "yaw " << yaw << " roll " << roll << " px/unit " << px_per_unit;
        worst = std::max(worst, d);
      }
    }
  }
  for (test::Shape shape : test::kAllShapes) {
    worst = std::max(worst, WorstDifference(test::DrawShape(shape, 200, 150)));
  }
  RecordProperty("worst_abs_difference", std::to_string(worst));
  std::printf("dm642 Zernike: worst |fixed - float| = %.2e\n", worst);
}

TEST_F(Dm642Zernike, ErrorsLeaveZeros) {
  int32_t q15[DM642_ZERNIKE_MOMENTS];
  const cv::Mat empty = cv::Mat::zeros(10, 10, CV_8UC1);
  EXPECT_EQ(dm642_zernike_magnitudes_q15(empty.ptr(), 10, 10, 10, tables_.get(), grid_.data(), q15),
            DM642_ERR_EMPTY);
  EXPECT_EQ(q15[0], 0);
  cv::Mat one = empty.clone();
  one.at<uint8_t>(4, 4) = 255;
  EXPECT_EQ(dm642_zernike_magnitudes_q15(one.ptr(), 10, 10, 10, tables_.get(), grid_.data(), q15),
            DM642_ERR_NO_EXTENT);
  EXPECT_EQ(
      dm642_zernike_magnitudes_q15(empty.ptr(), 10, 1100, 1, tables_.get(), grid_.data(), q15),
      DM642_ERR_DOMAIN);
  // Beyond 2^19 set pixels (a 1000 x 1000 square): out of the wide path's domain.
  const cv::Mat full(1000, 1000, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(
      dm642_zernike_magnitudes_q15(full.ptr(), 1000, 1000, 1000, tables_.get(), grid_.data(), q15),
      DM642_ERR_DOMAIN);
  EXPECT_EQ(q15[0], 0);
}

// Regions beyond 256 px a side take the second-order pass (WideDisk): as
// close to float as the narrow path on 400 to 700 px silhouettes, and equal
// to the narrow path, to a few LSB, on a silhouette both can measure.
TEST_F(Dm642Zernike, WideRegionsNeedNoDecimation) {
  double worst = 0;
  for (double yaw : {0.0, 45.0, 120.0}) {
    for (double px_per_unit : {260.0, 420.0}) {
      const cv::Mat mask = test::ProjectAirframe({15, yaw, -20}, 720, px_per_unit);
      const double d = WorstDifference(mask);
      EXPECT_LE(d, 2e-3) << "yaw " << yaw << " px/unit " << px_per_unit;
      worst = std::max(worst, d);
    }
  }
  worst = std::max(worst, WorstDifference(test::DrawShape(test::Shape::kAirliner, 800, 600)));
  std::printf("dm642 Zernike, wide regions: worst |fixed - float| = %.2e\n", worst);
  // One silhouette, narrow (200 x 200 region) and wide (the same in 300 x 300).
  const cv::Mat narrow = test::ProjectAirframe({10, 30, 10}, 200, 110);
  cv::Mat wide = cv::Mat::zeros(300, 300, CV_8UC1);
  narrow.copyTo(wide(cv::Rect(37, 61, 200, 200)));
  int32_t a[DM642_ZERNIKE_MOMENTS], b[DM642_ZERNIKE_MOMENTS];
  ASSERT_EQ(
      dm642_zernike_magnitudes_q15(narrow.ptr(), 200, 200, 200, tables_.get(), grid_.data(), a), 0);
  ASSERT_EQ(dm642_zernike_magnitudes_q15(wide.ptr(), 300, 300, 300, tables_.get(), grid_.data(), b),
            0);
  int32_t lsb = 0;
  for (int j = 0; j < DM642_ZERNIKE_MOMENTS; ++j) lsb = std::max(lsb, std::abs(a[j] - b[j]));
  EXPECT_LE(lsb, 4);
}

}  // namespace
}  // namespace uavtb::perception
