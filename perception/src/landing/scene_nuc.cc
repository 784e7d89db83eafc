// Registration-based LMS non-uniformity correction (landing/scene_nuc.h).
#include "uavtb/perception/landing/scene_nuc.h"

#include <cmath>

#include "bgsub/ego_warp.h"

namespace uavtb::perception {

Status SceneNucOptions::Validate() const {
  if (Status s = detail::CheckRange("nuc", "mu", mu, 1e-6, 1); !s.ok()) return s;
  return detail::CheckRange("nuc", "gate", gate, 1e-3, 255);
}

SceneNuc::SceneNuc(const SceneNucOptions& options) : opt_(options) {}

void SceneNuc::Reset() {
  offsets_.release();
  previous_.release();
}

cv::Mat SceneNuc::Correct(const cv::Mat& raw) const {
  CV_Assert(raw.type() == CV_8UC1 || raw.type() == CV_32FC1);
  cv::Mat out;
  raw.convertTo(out, CV_32F);
  if (offsets_.size() == out.size()) out -= offsets_;
  return out;
}

void SceneNuc::Update(const cv::Mat& corrected, const cv::Matx33d* H) {
  CV_Assert(corrected.type() == CV_32FC1);
  if (offsets_.size() != corrected.size()) {
    offsets_ = cv::Mat::zeros(corrected.size(), CV_32FC1);
    previous_.release();
  }
  if (!previous_.empty() && H != nullptr && detail::UsableHomography(*H)) {
    detail::WarpBilinear(previous_, *H, warped_);
    detail::NoHistoryMask(*H, corrected.size(), uncovered_);
    const float mu = static_cast<float>(opt_.mu), gate = static_cast<float>(opt_.gate);
    double sum = 0;
    for (int y = 0; y < corrected.rows; ++y) {
      const float* c = corrected.ptr<float>(y);
      const float* w = warped_.ptr<float>(y);
      const uchar* u = uncovered_.ptr<uchar>(y);
      float* o = offsets_.ptr<float>(y);
      for (int x = 0; x < corrected.cols; ++x) {
        const float e = c[x] - w[x];
        if (!u[x] && std::abs(e) <= gate) o[x] += mu * e;
        sum += o[x];
      }
    }
    offsets_ -= sum / static_cast<double>(offsets_.total());
  }
  corrected.copyTo(previous_);
}

}  // namespace uavtb::perception
