#include "uavtb/render/pixel_convert.h"

#include <gtest/gtest.h>

#include <vector>

namespace uavtb::render::internal {
namespace {

TEST(PixelConvertTest, RgbBottomUpBecomesBgrTopDown) {
  // 3 x 2 image; the read-back's first row is the image's bottom row.
  const std::vector<unsigned char> rgb = {
      10, 11, 12, 20, 21, 22, 30, 31, 32,  // bottom row
      40, 41, 42, 50, 51, 52, 60, 61, 62,  // top row
  };
  cv::Mat bgr;
  RgbBottomUpToBgr(rgb.data(), 3, 2, &bgr);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), cv::Size(3, 2));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(42, 41, 40));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 2), cv::Vec3b(62, 61, 60));
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 1), cv::Vec3b(22, 21, 20));
}

TEST(PixelConvertTest, OddWidthRowsArePacked) {
  std::vector<unsigned char> rgb(5 * 3 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<unsigned char>(i);
  cv::Mat bgr;
  RgbBottomUpToBgr(rgb.data(), 5, 3, &bgr);
  // Image row 0 is read-back row 2, starting at byte 2 * 15.
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(32, 31, 30));
  EXPECT_EQ(bgr.at<cv::Vec3b>(2, 4), cv::Vec3b(14, 13, 12));
}

TEST(PixelConvertTest, DepthIsLinearisedAndFlipped) {
  const double zn = 0.1, zf = 100.0;
  auto window_depth = [&](double z) {  // the perspective mapping being inverted
    return static_cast<float>((1.0 / zn - 1.0 / z) / (1.0 / zn - 1.0 / zf));
  };
  // 2 x 2, bottom row first.
  const std::vector<float> depth = {window_depth(0.1), window_depth(4.5), window_depth(20.0), 1.0f};
  cv::Mat depth_m;
  DepthBottomUpToMetres(depth.data(), 2, 2, zn, zf, &depth_m);
  ASSERT_EQ(depth_m.type(), CV_32FC1);
  EXPECT_NEAR(depth_m.at<float>(1, 0), 0.1, 1e-6);
  EXPECT_NEAR(depth_m.at<float>(1, 1), 4.5, 1e-4);
  EXPECT_NEAR(depth_m.at<float>(0, 0), 20.0, 1e-3);
  EXPECT_NEAR(depth_m.at<float>(0, 1), 100.0, 5e-3);  // nothing drawn: far plane
}

TEST(PixelConvertTest, SegmentationColoursDecodeToLabels) {
  // Colours are segid + 1 in r + 256 g + 65536 b.
  const std::vector<std::uint16_t> label_of_color = {0, 0, 7, 3};  // segid 0: ground
  const std::vector<unsigned char> rgb = {
      0, 0, 0, 1, 0, 0, 2, 0, 0,  // bottom row: background, ground, label 7
      3, 0, 0, 2, 0, 0, 0, 1, 0,  // top row: label 3, label 7, colour 256 (unknown)
  };
  cv::Mat object_id;
  std::vector<PixelStats> stats(8);
  DecodeSegmentation(rgb.data(), cv::Rect(0, 0, 3, 2), label_of_color, &object_id, &stats);
  ASSERT_EQ(object_id.type(), CV_16UC1);
  EXPECT_EQ(object_id.at<std::uint16_t>(0, 0), 3);
  EXPECT_EQ(object_id.at<std::uint16_t>(0, 1), 7);
  EXPECT_EQ(object_id.at<std::uint16_t>(0, 2), 0);
  EXPECT_EQ(object_id.at<std::uint16_t>(1, 0), 0);
  EXPECT_EQ(object_id.at<std::uint16_t>(1, 1), 0);
  EXPECT_EQ(object_id.at<std::uint16_t>(1, 2), 7);
  EXPECT_EQ(stats[7].count, 2);
  EXPECT_EQ(stats[7].u_min, 1);
  EXPECT_EQ(stats[7].u_max, 2);
  EXPECT_EQ(stats[7].v_min, 0);
  EXPECT_EQ(stats[7].v_max, 1);
  EXPECT_EQ(stats[3].count, 1);
  EXPECT_EQ(stats[0].count, 0);
}

TEST(PixelConvertTest, SegmentationOfARectangleUsesImageCoordinates) {
  // A 2 x 1 read-back of the rectangle at (10, 20): stats only, no image.
  const std::vector<std::uint16_t> label_of_color = {0, 5};
  const std::vector<unsigned char> rgb = {0, 0, 0, 1, 0, 0};
  std::vector<PixelStats> stats(6);
  DecodeSegmentation(rgb.data(), cv::Rect(10, 20, 2, 1), label_of_color, nullptr, &stats);
  EXPECT_EQ(stats[5].count, 1);
  EXPECT_EQ(stats[5].u_min, 11);
  EXPECT_EQ(stats[5].v_min, 20);
}

TEST(PixelConvertTest, CountCoveredPixels) {
  const std::vector<unsigned char> rgb = {0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0, 0};
  EXPECT_EQ(CountCoveredPixels(rgb.data(), 2, 2), 2);
}

}  // namespace
}  // namespace uavtb::render::internal
