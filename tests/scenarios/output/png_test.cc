// The dataset PNG encoder: lossless for every type it writes, readable by
// OpenCV, and a clear error for the others.
#include "uavtb/scenarios/output/png.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace uavtb::scenarios {
namespace {

cv::Mat Decode(const std::string& png) {
  const std::vector<unsigned char> buf(png.begin(), png.end());
  return cv::imdecode(buf, cv::IMREAD_UNCHANGED);
}

TEST(PngEncode, RoundTripsColourGreyAndSixteenBit) {
  cv::Mat bgr(37, 53, CV_8UC3), grey(37, 53, CV_8UC1), deep(37, 53, CV_16UC1);
  cv::randu(bgr, 0, 256);
  cv::randu(grey, 0, 256);
  cv::randu(deep, 0, 65536);
  deep.at<std::uint16_t>(0, 0) = 0x1234;  // byte order: must come back as written
  for (bool sub : {true, false}) {
    for (const cv::Mat& m : {bgr, grey, deep}) {
      StatusOr<std::string> png = EncodePng(m, sub);
      ASSERT_TRUE(png.ok()) << png.status().message();
      const cv::Mat back = Decode(png.value());
      ASSERT_EQ(back.type(), m.type());
      ASSERT_EQ(back.size(), m.size());
      EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0);
    }
  }
  // Deterministic bytes.
  EXPECT_EQ(EncodePng(bgr, true).value(), EncodePng(bgr, true).value());
}

TEST(PngEncode, RejectsOtherTypes) {
  StatusOr<std::string> png = EncodePng(cv::Mat(4, 4, CV_32FC1, cv::Scalar(1)), true);
  ASSERT_FALSE(png.ok());
  EXPECT_NE(png.status().message().find("unsupported image type"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::scenarios
