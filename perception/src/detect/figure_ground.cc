#include "uavtb/perception/detect/figure_ground.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <tuple>

#include "uavtb/core/frames.h"
#include "uavtb/perception/pipeline/leader_moments_internal.h"

namespace uavtb::perception {
namespace {

// o = min(R - G, 2 (G - B)) of a BGR pixel: large on the orange livery only.
int Orange(const cv::Vec3b& p) { return std::min(p[2] - p[1], 2 * (p[1] - p[0])); }

// The blob's horizontal extent at `level` of its peak contrast: the column
// profile (each column's largest |grey - background| over the blob's rows
// and one row above and below, after a 3-row vertical mean that takes the
// noise's peaks off) cut at its floor (the profile off the blob) plus level
// x (peak - floor), with sub-pixel crossings. A fixed threshold's extent
// grows with blur (each edge becomes a ramp of the blur's length: the leader
// under horizontal motion blur of 11 px came out 5.4 px, a third, too wide)
// and shrinks with contrast; a level of the peak does neither as much, and
// above the floor noise does not widen it. The rendered leader's thin rotor
// discs at its ends have a third to a half of its hull's contrast, so the
// level must stay below that. 0.15: in leader_follower's closed loop (seed
// 1, 40 s) the range from the width was biased +0.84 m at 18.8 m at 0.25
// (widths 4.5 % narrow), +0.5 m at 0.2, and the formation RMS was 1.41,
// 1.12 and 0.90 m at 0.25, 0.2 and 0.15 (the colour box: 0.78 m). Blur's
// ramps still widen it: horizontal motion blur of 11 px adds about 5 px to
// a 10 px leader (docs/pipelines.md: where color_blob breaks). Returns (left,
// right) in window pixels, continuous edges.
std::pair<double, double> LevelExtent(const cv::Mat& diff, const cv::Rect& box, double level) {
  const int pad = std::max(2, box.width / 2);
  const int c0 = std::max(0, box.x - pad), c1 = std::min(diff.cols, box.br().x + pad);
  const int r0 = std::max(0, box.y - 1), r1 = std::min(diff.rows, box.br().y + 1);
  std::vector<double> profile(static_cast<size_t>(c1 - c0), 0.0);
  cv::Mat smooth;
  cv::blur(diff, smooth, cv::Size(1, 3));
  for (int r = r0; r < r1; ++r) {
    const uchar* d = smooth.ptr<uchar>(r);
    for (int c = c0; c < c1; ++c) profile[c - c0] = std::max<double>(profile[c - c0], d[c]);
  }
  const auto peak_it = std::max_element(profile.begin(), profile.end());
  // The profile's floor, off the blob: the largest of a column's noisy
  // differences is not 0 but about 1.5 deviations of their noise. Levels
  // are taken above it, so noise does not widen the blob.
  std::vector<double> outside;
  for (int c = c0; c < c1; ++c) {
    if (c < box.x - 1 || c > box.br().x) outside.push_back(profile[c - c0]);
  }
  double floor = 0;
  if (!outside.empty()) {
    std::nth_element(outside.begin(), outside.begin() + outside.size() / 2, outside.end());
    floor = std::min(outside[outside.size() / 2], 0.5 * *peak_it);
  }
  const double half = floor + level * (*peak_it - floor);
  const int peak = static_cast<int>(peak_it - profile.begin());
  // Walk out from the peak to the last column at or above half.
  int l = peak, r = peak;
  while (l > 0 && profile[l - 1] >= half) --l;
  while (r + 1 < static_cast<int>(profile.size()) && profile[r + 1] >= half) ++r;
  // Sub-pixel: the crossing between the last column above half and the next,
  // pixel i covering [i - 0.5, i + 0.5].
  auto crossing = [&](int inside, int outside) {
    if (outside < 0 || outside >= static_cast<int>(profile.size())) return inside + 0.5 * (inside - outside < 0 ? 1 : -1);
    const double a = profile[inside], b = profile[outside];
    const double t = a > b ? (a - half) / (a - b) : 0.5;
    return inside + (outside - inside) * t;
  };
  return {c0 + crossing(l, l - 1), c0 + crossing(r, r + 1)};
}

}  // namespace

Status FigureGroundOptions::Validate() const {
  for (const auto& [name, value] : {std::tuple{"threshold_min", threshold_min},
                                    {"window_widths_x", window_widths_x},
                                    {"window_widths_y", window_widths_y},
                                    {"background_widths", background_widths},
                                    {"min_area_fraction", min_area_fraction},
                                    {"max_area_fraction", max_area_fraction},
                                    {"colour_margin", colour_margin},
                                    {"colour_k", colour_k}}) {
    if (!(value >= 0) || !std::isfinite(value)) {
      return Status::Error(std::string("figure_ground: ") + name + " must be >= 0, got " +
                           FormatNumber(value));
    }
  }
  if (window_min_px < 8) {
    return Status::Error("figure_ground: window_min_px must be >= 8, got " +
                         std::to_string(window_min_px));
  }
  if (!(edge_level > 0 && edge_level < 1)) {
    return Status::Error("figure_ground: edge_level must be in (0, 1), got " + FormatNumber(edge_level));
  }
  if (max_area_fraction < min_area_fraction) {
    return Status::Error("figure_ground: max_area_fraction must be >= min_area_fraction");
  }
  return Status::Ok();
}

Detections FigureGroundDetector::Detect(const render::Frame& frame, const DetectionPrior& prior,
                                        double noise_sigma) {
  window_ = cv::Rect();
  if (!frame.valid || frame.image.type() != CV_8UC3) return {};
  const double w = std::max(3.0, prior.width_px);
  const int ww = std::max(opt_.window_min_px, static_cast<int>(std::lround(opt_.window_widths_x * w)));
  const int wh = std::max(opt_.window_min_px * 3 / 4,
                          static_cast<int>(std::lround(opt_.window_widths_y * w)));
  window_ = cv::Rect(static_cast<int>(std::lround(prior.uv.x())) - ww / 2,
                     static_cast<int>(std::lround(prior.uv.y())) - wh / 2, ww, wh) &
            cv::Rect(0, 0, frame.image.cols, frame.image.rows);
  if (window_.width < 8 || window_.height < 8) return {};

  cv::Mat colour = frame.image(window_).clone();
  if (const double s = adapt_.SmoothingPx(noise_sigma); s > 0) {
    cv::GaussianBlur(colour, colour, cv::Size(), s);
  }
  const double residual = adapt_.ResidualSigma(noise_sigma);
  cv::Mat grey;
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  // Grey averages the channels (0.299, 0.587, 0.114): 0.67 of one channel's noise.
  const double grey_noise = 0.67 * residual;
  const cv::Mat background = internal::RowMedianPatch(
      grey, cv::Rect(0, 0, grey.cols, grey.rows),
      std::max(5, static_cast<int>(std::lround(opt_.background_widths * w))));
  cv::Mat diff, mask;
  cv::absdiff(grey, background, diff);
  const double threshold = std::max(opt_.threshold_min, adapt_.threshold_k * grey_noise);
  cv::threshold(diff, mask, threshold, 255, cv::THRESH_BINARY);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));

  // The window's own orange, as a median over a subsample of its pixels.
  std::vector<int> window_orange;
  window_orange.reserve(static_cast<size_t>(colour.total() / 4 + 1));
  for (int r = 0; r < colour.rows; r += 2) {
    for (int c = 0; c < colour.cols; c += 2) window_orange.push_back(Orange(colour.at<cv::Vec3b>(r, c)));
  }
  std::nth_element(window_orange.begin(), window_orange.begin() + window_orange.size() / 2,
                   window_orange.end());
  const double background_orange = window_orange[window_orange.size() / 2];

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double expected_area = w * w / 3.0;
  Detections out;
  for (int i = 1; i < n; ++i) {
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < opt_.min_area_fraction * expected_area || area > opt_.max_area_fraction * expected_area) {
      continue;
    }
    if (box.x == 0 || box.y == 0 || box.br().x >= mask.cols || box.br().y >= mask.rows) continue;
    double sum = 0;
    for (int r = box.y; r < box.br().y; ++r) {
      const int* l = labels.ptr<int>(r);
      for (int c = box.x; c < box.br().x; ++c) {
        if (l[c] == i) sum += Orange(colour.at<cv::Vec3b>(r, c));
      }
    }
    const double mean_orange = sum / area;
    // o's noise per pixel: 2 (G - B) has 2 sqrt(2) of one channel's.
    const double orange_noise = 2.0 * std::sqrt(2.0) * residual / std::sqrt(static_cast<double>(area));
    const double excess = mean_orange - background_orange;
    if (excess < std::max(opt_.colour_margin, opt_.colour_k * orange_noise)) continue;
    Detection d;
    const auto [left, right] = LevelExtent(diff, box, opt_.edge_level);
    d.box = cv::Rect2d(window_.x + left, window_.y + box.y - 0.5, right - left, box.height);
    d.centroid_px = Vec2(window_.x + centroids.at<double>(i, 0), window_.y + centroids.at<double>(i, 1));
    d.area_px = area;
    d.score = std::clamp(excess / 60.0, 0.0, 1.0);
    out.push_back(d);
  }
  std::sort(out.begin(), out.end(), [&](const Detection& a, const Detection& b) {
    return (a.centroid_px - prior.uv).squaredNorm() < (b.centroid_px - prior.uv).squaredNorm();
  });
  return out;
}

}  // namespace uavtb::perception
