// Image comparisons shared by the tests.
#pragma once

#include <opencv2/core.hpp>

namespace uavtb::testing {

// Same size, type and every pixel.
inline bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

}  // namespace uavtb::testing
