// Distance maps of free space averaged over frames, and the spot
// (landing/spot_selection.h).
#include "uavtb/perception/landing/spot_selection.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "bgsub/ego_warp.h"

namespace uavtb::perception {
namespace {

// Frame pixels to the pixels of a grid shrunk by s: an INTER_AREA cell j
// covers frame pixels [s j, s j + s), centre s (j + 0.5) - 0.5.
cv::Matx33d FrameToGrid(int s) {
  const double k = 1.0 / s, t = 0.5 / s - 0.5;
  return {k, 0, t, 0, k, t, 0, 0, 1};
}

}  // namespace

Status SpotSelectionOptions::Validate() const {
  if (history < 1 || history > 1000) {
    return Status::Error("spot_selection: history must be in [1, 1000], got " +
                         std::to_string(history));
  }
  if (!(lambda_c >= 0) || !std::isfinite(lambda_c)) {
    return Status::Error("spot_selection: lambda_c must be >= 0, got " + FormatNumber(lambda_c));
  }
  return Status::Ok();
}

cv::Mat FreeSpaceDistance(const cv::Mat& obstacle_mask) {
  CV_Assert(obstacle_mask.type() == CV_8UC1);
  // The outside of the image is an obstacle: a one-pixel frame of obstacle
  // around the mask, so the outermost pixels are at distance 1 from it.
  cv::Mat free;
  cv::copyMakeBorder(obstacle_mask == 0, free, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat d;
  cv::distanceTransform(free, d, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return d(cv::Rect(1, 1, obstacle_mask.cols, obstacle_mask.rows)).clone();
}

SpotSelector::SpotSelector(const SpotSelectionOptions& options) : opt_(options) {}

void SpotSelector::Reset() { maps_.clear(); }

SpotChoice SpotSelector::Update(const cv::Mat& mask, int scale, const cv::Matx33d* H,
                                std::optional<cv::Point2d> centre_px) {
  CV_Assert(mask.type() == CV_8UC1 && scale >= 1);
  const cv::Matx33d to_grid = FrameToGrid(scale);
  if (!maps_.empty() &&
      (maps_.front().distance.size() != mask.size() || (H && !detail::UsableHomography(*H)))) {
    maps_.clear();
  }
  if (H != nullptr) {
    const cv::Matx33d step = to_grid * *H * to_grid.inv();
    for (Map& m : maps_) m.H_now = step * m.H_now;
  }
  maps_.push_front({FreeSpaceDistance(mask), cv::Matx33d::eye()});
  while (static_cast<int>(maps_.size()) > opt_.history) maps_.pop_back();

  // Each older map is warped (bgsub's tiled bilinear warp) and counts only
  // where its own frame covers the current one.
  sum_ = cv::Mat::zeros(mask.size(), CV_32FC1);
  count_ = cv::Mat::zeros(mask.size(), CV_32FC1);
  for (const Map& m : maps_) {
    if (m.H_now == cv::Matx33d::eye()) {
      sum_ += m.distance;
      count_ += 1.0;
      continue;
    }
    detail::WarpBilinear(m.distance, m.H_now, warped_);
    detail::NoHistoryMask(m.H_now, mask.size(), outside_);
    for (int y = 0; y < mask.rows; ++y) {
      const float* w = warped_.ptr<float>(y);
      const uchar* out = outside_.ptr<uchar>(y);
      float* sum = sum_.ptr<float>(y);
      float* count = count_.ptr<float>(y);
      for (int x = 0; x < mask.cols; ++x) {
        if (out[x]) continue;
        sum[x] += w[x];
        count[x] += 1.0f;
      }
    }
  }
  cv::divide(sum_, cv::max(count_, 1.0), mean_);

  // The mean-distance map is in grid pixels; c and |p - c| in frame pixels.
  const cv::Point2d c =
      centre_px.value_or(cv::Point2d(0.5 * scale * mask.cols - 0.5, 0.5 * scale * mask.rows - 0.5));
  SpotChoice best;
  for (int y = 0; y < mask.rows; ++y) {
    const float* d = mean_.ptr<float>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!(d[x] > 0)) continue;
      const double clearance = scale * static_cast<double>(d[x]);
      if (best.found && clearance <= best.score) continue;  // S <= clearance
      const cv::Point2d p(scale * (x + 0.5) - 0.5, scale * (y + 0.5) - 0.5);
      const double s = clearance - opt_.lambda_c * std::sqrt((p.x - c.x) * (p.x - c.x) +
                                                             (p.y - c.y) * (p.y - c.y));
      if (!best.found || s > best.score) best = {true, p, clearance, s};
    }
  }
  return best;
}

}  // namespace uavtb::perception
