// The line-plot renderer's axes: linear and logarithmic ticks, and points
// placed by a logarithmic y axis at equal spacing per decade.
#include "uavtb/scenarios/output/plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace uavtb::scenarios {
namespace {

void ExpectTicks(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << k;
}

TEST(PlotTicks, LinearTicksAreNiceSteps) {
  ExpectTicks(NiceTicks(0, 10, 5), {0, 2, 4, 6, 8, 10});
  // -0.3 / 0.1 is -2.9999999999999996 in doubles: the end ticks are kept.
  ExpectTicks(NiceTicks(-0.3, 0.3, 6), {-0.3, -0.2, -0.1, 0, 0.1, 0.2, 0.3});
}

TEST(PlotTicks, LogTicksAreOneTwoFivePerDecadeThenDecadesAlone) {
  const std::vector<double> dense = LogTicks(-0.35, 2.1);  // 0.45 .. 126
  const std::vector<double> want = {0.5, 1, 2, 5, 10, 20, 50, 100};
  ASSERT_EQ(dense.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(dense[k], want[k], 1e-12 * want[k]);
  const std::vector<double> sparse = LogTicks(-1, 3.5);
  ASSERT_EQ(sparse.size(), 5u);
  EXPECT_NEAR(sparse.front(), 0.1, 1e-15);
  EXPECT_NEAR(sparse.back(), 1000, 1e-9);
}

// The y pixel of the centres of the points drawn in `colour`, top to bottom.
std::vector<double> PointRows(const cv::Mat& img, const cv::Scalar& colour) {
  cv::Mat mask;
  cv::inRange(img, colour - cv::Scalar(30, 30, 30), colour + cv::Scalar(30, 30, 30), mask);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids);
  std::vector<double> rows;
  for (int i = 1; i < n; ++i) rows.push_back(centroids.at<double>(i, 1));
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST(PlotLogAxis, EachDecadeTakesTheSameHeight) {
  PlotSpec spec;
  spec.log_y = true;
  PlotSeries s{"", {0, 1, 2, 3}, {1000, 100, 10, 1}, cv::Scalar(0, 160, 0)};
  s.points = true;
  spec.series.push_back(s);
  // Zero and negative values have no place on the axis: left out, not drawn.
  spec.series.push_back({"", {0, 1}, {0, -5}, cv::Scalar(0, 0, 200)});
  const cv::Mat img = RenderPlot(spec);
  ASSERT_EQ(img.size(), cv::Size(spec.width, spec.height));
  const std::vector<double> rows = PointRows(img, s.color);
  ASSERT_EQ(rows.size(), 4u);
  const double decade = rows[1] - rows[0];
  EXPECT_GT(decade, 50);
  EXPECT_NEAR(rows[2] - rows[1], decade, 2.0);
  EXPECT_NEAR(rows[3] - rows[2], decade, 2.0);
  // On a linear axis the same values crowd into the bottom tenth.
  spec.log_y = false;
  const std::vector<double> linear = PointRows(RenderPlot(spec), s.color);
  ASSERT_GE(linear.size(), 2u);
  EXPECT_LT(linear.back() - linear[linear.size() - 2], 0.2 * decade);
}

}  // namespace
}  // namespace uavtb::scenarios
