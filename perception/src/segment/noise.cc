#include "uavtb/perception/segment/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>

#include "uavtb/core/frames.h"

namespace uavtb::perception {

double EstimateNoiseSigma(const cv::Mat& image, int row_step, const cv::Mat& mask) {
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3)) return 0.0;
  const int ch = image.channels();
  std::array<long, 256> h{};
  long n = 0;
  for (int r = 0; r < image.rows; r += std::max(1, row_step)) {
    const uchar* p = image.ptr<uchar>(r);
    const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(r);
    for (int c = 0; c + 1 < image.cols; ++c) {
      if (m != nullptr && (m[c] == 0 || m[c + 1] == 0)) continue;
      for (int k = 0; k < ch; ++k) ++h[std::abs(p[(c + 1) * ch + k] - p[c * ch + k])];
      n += ch;
    }
  }
  if (n == 0) return 0.0;
  // The median of the differences, interpolated within its histogram bin
  // (whole grey levels would make the estimate jump by 1 / 0.95).
  long seen = 0;
  for (int v = 0; v < 256; ++v) {
    if (2 * (seen + h[v]) >= n) {
      const double within = h[v] > 0 ? (0.5 * n - seen) / static_cast<double>(h[v]) : 0.0;
      const double median = std::max(0.0, v - 0.5 + within);
      return median / (0.6745 * std::sqrt(2.0));
    }
    seen += h[v];
  }
  return 255.0;
}

Status NoiseAdaptOptions::Validate() const {
  for (const auto& [name, value] : {std::tuple{"noise_floor", noise_floor}, {"threshold_k", threshold_k}}) {
    if (!(value >= 0) || !std::isfinite(value)) {
      return Status::Error(std::string("adapt: ") + name + " must be >= 0, got " + FormatNumber(value));
    }
  }
  if (!(blur_ratio > 0) || !std::isfinite(blur_ratio)) {
    return Status::Error("adapt: blur_ratio must be > 0, got " + FormatNumber(blur_ratio));
  }
  if (!(max_blur_px >= 0.8 && max_blur_px <= 10)) {
    return Status::Error("adapt: max_blur_px must be in [0.8, 10], got " + FormatNumber(max_blur_px));
  }
  return Status::Ok();
}

double NoiseAdaptOptions::SmoothingPx(double sigma) const {
  if (!enabled || !(sigma > noise_floor)) return 0.0;
  return std::clamp(sigma / blur_ratio, 0.8, max_blur_px);
}

double NoiseAdaptOptions::ResidualSigma(double sigma) const {
  const double s = SmoothingPx(sigma);
  return s > 0 ? sigma / (2.0 * std::sqrt(kPi) * s) : sigma;
}

}  // namespace uavtb::perception
