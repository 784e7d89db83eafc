#include "detect/subpixel_extent.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace uavtb::perception::detail {
namespace {
// Coverage below this counts as none: on a textured background the unmixed
// coverage of pure background pixels scatters by about this much, and the
// rim columns of a small blob would otherwise collect it.
constexpr double kAlphaFloor = 0.1;

double Dist2(const cv::Vec3b& p, const cv::Vec3d& bg) {
  const cv::Vec3d d = cv::Vec3d(p) - bg;
  return d.dot(d);
}

// Median colour of the ring's outline, skipping target pixels.
std::optional<cv::Vec3d> RingMedian(const cv::Mat& bgr, const cv::Mat& mask, const cv::Rect& ring) {
  std::array<std::vector<int>, 3> samples;
  auto sample = [&](int x, int y) {
    if (mask.at<uchar>(y, x)) return;
    const cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
    for (int k = 0; k < 3; ++k) samples[k].push_back(p[k]);
  };
  for (int x = ring.x; x < ring.br().x; ++x) {
    sample(x, ring.y);
    sample(x, ring.br().y - 1);
  }
  for (int y = ring.y + 1; y < ring.br().y - 1; ++y) {
    sample(ring.x, y);
    sample(ring.br().x - 1, y);
  }
  if (samples[0].size() < 8) return std::nullopt;
  cv::Vec3d median;
  for (int k = 0; k < 3; ++k) {
    auto mid = samples[k].begin() + samples[k].size() / 2;
    std::nth_element(samples[k].begin(), mid, samples[k].end());
    median[k] = *mid;
  }
  return median;
}

// Mean of the thresholded pixels within 90 % of the largest distance from bg:
// the fully covered ones, not the anti-aliased rim.
cv::Vec3d TargetColour(const cv::Mat& bgr, const cv::Mat& mask, const cv::Rect& box,
                       const cv::Vec3d& bg) {
  double max_d2 = 0;
  for (int y = box.y; y < box.br().y; ++y) {
    for (int x = box.x; x < box.br().x; ++x) {
      if (mask.at<uchar>(y, x)) max_d2 = std::max(max_d2, Dist2(bgr.at<cv::Vec3b>(y, x), bg));
    }
  }
  cv::Vec3d sum(0, 0, 0);
  int n = 0;
  for (int y = box.y; y < box.br().y; ++y) {
    for (int x = box.x; x < box.br().x; ++x) {
      const cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
      if (mask.at<uchar>(y, x) && Dist2(p, bg) >= 0.81 * max_d2) {
        sum += cv::Vec3d(p);
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : bg;
}

bool Touches(const cv::Mat& support, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy) {
    const uchar* row = support.ptr<uchar>(y + dy);
    if (row[x - 1] || row[x] || row[x + 1]) return true;
  }
  return false;
}

// Position between column centres where profile[] first reaches `target`,
// scanning from index `from` by `step` (+1 rightwards, -1 leftwards).
double Crossing(const std::vector<double>& profile, int from, int step, double target) {
  double prev = 0;
  for (int i = from; i >= 0 && i < static_cast<int>(profile.size()); i += step) {
    if (profile[i] >= target) return i - step * (profile[i] - target) / (profile[i] - prev);
    prev = profile[i];
  }
  return from;
}

}  // namespace

std::optional<Vec2> SubpixelExtentX(const cv::Mat& bgr, const cv::Mat& mask, const cv::Mat& support,
                                    const cv::Rect& box, double level) {
  const cv::Rect ring(box.x - 2, box.y - 2, box.width + 4, box.height + 4);
  if ((ring & cv::Rect(0, 0, bgr.cols, bgr.rows)) != ring) return std::nullopt;
  const std::optional<cv::Vec3d> bg = RingMedian(bgr, mask, ring);
  if (!bg) return std::nullopt;
  const cv::Vec3d fg_bg = TargetColour(bgr, mask, box, *bg) - *bg;
  const double contrast2 = fg_bg.dot(fg_bg);
  if (contrast2 < 40.0 * 40.0) return std::nullopt;

  // Column profile over the ring's interior (box grown by one pixel); index 0
  // is column box.x - 1.
  const int x_first = box.x - 1, n_cols = box.width + 2;
  std::vector<double> profile(n_cols, 0.0);
  for (int y = box.y - 1; y <= box.br().y; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    for (int i = 0; i < n_cols; ++i) {
      const int x = x_first + i;
      if (!Touches(support, x, y)) continue;
      const double a = (cv::Vec3d(row[x]) - *bg).dot(fg_bg) / contrast2;
      profile[i] += std::clamp((a - kAlphaFloor) / (1 - kAlphaFloor), 0.0, 1.0);
    }
  }
  // Reference chord near each edge: the peak over the fifth of the box next
  // to it (for a quadrotor from behind, the outer part of a rotor disc, whose
  // centre lies 22 % in; not the arms and body further in).
  const int window =
      std::min(box.width, std::max(2, static_cast<int>(std::lround(0.2 * box.width))));
  const double ref_left = *std::max_element(profile.begin() + 1, profile.begin() + 1 + window);
  const double ref_right = *std::max_element(profile.end() - 1 - window, profile.end() - 1);
  if (ref_left <= 0 || ref_right <= 0) return std::nullopt;
  const double left = Crossing(profile, 0, +1, level * ref_left) + x_first;
  const double right = Crossing(profile, n_cols - 1, -1, level * ref_right) + x_first;
  if (!(right > left)) return std::nullopt;
  return Vec2(left, right);
}

}  // namespace uavtb::perception::detail
