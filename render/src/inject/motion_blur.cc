#include "uavtb/render/inject/motion_blur.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>

namespace uavtb::render {
namespace {

class MotionBlur final : public Injector {
 public:
  explicit MotionBlur(const MotionBlurOptions& o) : options_(o) {
    MotionKernel(o.length, o.angle_deg).convertTo(kernel_, CV_32F);
  }
  const std::string& name() const override { return name_; }
  void Apply(Frame& frame, InjectContext& ctx) override {
    if (frame.image.empty()) return;
    CV_Assert(frame.image.depth() == CV_8U);
    frame.image.convertTo(unit_, CV_32F);
    // Correlation like imfilter; the kernel is odd-sized, so its centre is the anchor.
    cv::filter2D(unit_, blurred_, CV_32F, kernel_, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    blurred_.convertTo(frame.image, CV_8U);  // rounds and saturates
    if (ctx.record != nullptr) {
      ctx.record->push_back(
          {name_,
           {{"length", static_cast<double>(options_.length)}, {"angle_deg", options_.angle_deg}}});
    }
  }

 private:
  const std::string name_ = "motion_blur";
  MotionBlurOptions options_;
  cv::Mat kernel_;          // CV_32F
  cv::Mat unit_, blurred_;  // scratch, kept to avoid reallocating per frame
};

}  // namespace

Status MotionBlurOptions::Validate() const {
  if (length < 1) {
    return Status::Error("motion_blur: length must be >= 1, got " + std::to_string(length));
  }
  if (!std::isfinite(angle_deg)) {
    return Status::Error("motion_blur: angle_deg must be finite, got " + FormatNumber(angle_deg));
  }
  return Status::Ok();
}

std::unique_ptr<Injector> CreateMotionBlur(const MotionBlurOptions& options) {
  return std::make_unique<MotionBlur>(options);
}

// fspecial.m, case 'motion', step by step in the same double arithmetic; the
// comments give the MATLAB line each step mirrors.
cv::Mat MotionKernel(int length, double angle_deg) {
  constexpr double kEps = 0x1p-52;  // MATLAB eps
  constexpr double kLineWidth = 1;  // linewdt
  const double len = std::max(1, length);
  const double half = (len - 1) / 2;
  // phi = mod(THETA,180)/180*pi, with MATLAB's mod (result in [0, 180)).
  const double theta = angle_deg - std::floor(angle_deg / 180) * 180;
  const double phi = theta / 180 * std::numbers::pi;
  const double cosphi = std::cos(phi);
  const double sinphi = std::sin(phi);
  // sign(cosphi). cos(phi) is never exactly 0 here (pi/2 is not a double;
  // THETA = 90 gives 6e-17 > 0), so xsign is +-1 and 0:xsign:sx is never empty.
  const double xsign = cosphi > 0 ? 1 : -1;
  const double sx = std::trunc(half * cosphi + kLineWidth * xsign - len * kEps);
  const double sy = std::trunc(half * sinphi + kLineWidth - len * kEps);
  // [x,y] = meshgrid(0:xsign:sx, 0:sy): x(r,c) = c * xsign, y(r,c) = r.
  const int cols = static_cast<int>(std::abs(sx)) + 1;
  const int rows = static_cast<int>(sy) + 1;
  cv::Mat quarter(rows, cols, CV_64F);  // dist2line, later the line weights
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = c * xsign, y = r;
      double dist = y * cosphi - x * sinphi;  // dist2line
      const double rad = std::sqrt(x * x + y * y);
      // lastpix: beyond the line's end point but within its width; the
      // distance becomes the distance to the end point.
      if (rad >= half && std::abs(dist) <= kLineWidth) {
        const double x2lastpix = half - std::abs((x + dist * sinphi) / cosphi);
        dist = std::sqrt(dist * dist + x2lastpix * x2lastpix);
      }
      // dist2line = linewdt + eps - abs(dist2line); dist2line(dist2line<0) = 0
      quarter.at<double>(r, c) = std::max(0.0, kLineWidth + kEps - std::abs(dist));
    }
  }
  // h = rot90(dist2line,2); h(end+(1:end)-1,end+(1:end)-1) = dist2line: the
  // rotated copy top-left, the original bottom-right, overlapping in the
  // centre element (equal in both), zeros elsewhere.
  cv::Mat h = cv::Mat::zeros(2 * rows - 1, 2 * cols - 1, CV_64F);
  cv::flip(quarter, h(cv::Rect(0, 0, cols, rows)), -1);
  quarter.copyTo(h(cv::Rect(cols - 1, rows - 1, cols, rows)));
  h /= cv::sum(h)[0] + kEps * len * len;
  if (cosphi > 0) cv::flip(h, h, 0);  // flipud
  return h;
}

}  // namespace uavtb::render
