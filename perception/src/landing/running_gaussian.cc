// Running-Gaussian background on a warped two-channel model
// (landing/running_gaussian.h).
#include "uavtb/perception/landing/running_gaussian.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "bgsub/ego_warp.h"

namespace uavtb::perception {

Status RunningGaussianOptions::Validate() const {
  if (Status s = detail::CheckRange("running_gaussian", "alpha", alpha, 1e-6, 1); !s.ok()) return s;
  return detail::CheckRange("running_gaussian", "variance_max", variance_max, 1e-6, 65025);
}

RunningGaussianBackground::RunningGaussianBackground(const RunningGaussianOptions& options)
    : opt_(options) {}

void RunningGaussianBackground::Reset() {
  model_.release();
  variance_.release();
}

cv::Mat RunningGaussianBackground::background() const {
  cv::Mat b;
  if (!model_.empty()) cv::extractChannel(model_, b, 0);
  return b;
}

bool RunningGaussianBackground::Apply(const cv::Mat& grey, const cv::Matx33d* H) {
  if (grey.empty() || (grey.type() != CV_8UC1 && grey.type() != CV_32FC1)) return false;
  grey.convertTo(frame_, CV_32F);
  const cv::Size size = frame_.size();
  const bool restart =
      model_.empty() || model_.size() != size || (H != nullptr && !detail::UsableHomography(*H));
  if (restart) {
    const cv::Mat channels[] = {frame_, cv::Mat(size, CV_32FC1, cv::Scalar(opt_.variance_max))};
    cv::merge(channels, 2, model_);
    channels[1].copyTo(variance_);
    difference_.create(size, CV_32FC1);
    difference_.setTo(0);
    uncovered_.create(size, CV_8UC1);
    uncovered_.setTo(255);
    return true;
  }
  if (H != nullptr) {
    detail::WarpBilinear(model_, *H, warped_);
    cv::swap(model_, warped_);
    detail::NoHistoryMask(*H, size, uncovered_);
  } else {
    uncovered_.create(size, CV_8UC1);
    uncovered_.setTo(0);
  }
  difference_.create(size, CV_32FC1);
  variance_.create(size, CV_32FC1);
  const float a = static_cast<float>(opt_.alpha), keep = 1.0f - a;
  const float vmax = static_cast<float>(opt_.variance_max);
  for (int y = 0; y < size.height; ++y) {
    const float* I = frame_.ptr<float>(y);
    const uchar* no_history = uncovered_.ptr<uchar>(y);
    cv::Vec2f* m = model_.ptr<cv::Vec2f>(y);
    float* d = difference_.ptr<float>(y);
    float* v = variance_.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      if (no_history[x]) {
        m[x] = cv::Vec2f(I[x], vmax);
        d[x] = 0;
      } else {
        d[x] = I[x] - m[x][0];
        const float b = keep * m[x][0] + a * I[x];
        const float r = b - I[x];
        m[x] = cv::Vec2f(b, keep * m[x][1] + a * r * r);
      }
      v[x] = m[x][1];
    }
  }
  return true;
}

}  // namespace uavtb::perception
