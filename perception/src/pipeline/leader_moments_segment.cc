// Window geometry, the row-median background patch and blob extraction of the
// leader_moments pipeline (leader_moments_pipeline_internal.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "uavtb/perception/pipeline/leader_moments_internal.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

namespace uavtb::perception::internal {
namespace {

bool TouchesEdge(const cv::Rect& r, cv::Size window) {
  return r.x <= 0 || r.y <= 0 || r.x + r.width >= window.width || r.y + r.height >= window.height;
}

// The coverage-weighted silhouette of the components `group` of `labels`.
Blob MakeBlob(const cv::Mat& diff, const cv::Mat& labels, const std::vector<int>& group,
              const cv::Rect& group_box, cv::Point origin) {
  const cv::Rect roi = (group_box + cv::Size(6, 6) - cv::Point(3, 3)) & cv::Rect({}, diff.size());
  cv::Mat mask(roi.size(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < roi.height; ++y) {
    const int* l = labels.ptr<int>(roi.y + y) + roi.x;
    uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < roi.width; ++x) {
      m[x] = std::find(group.begin(), group.end(), l[x]) != group.end() ? 255 : 0;
    }
  }
  const cv::Mat d = diff(roi);
  cv::Mat d_blob = cv::Mat::zeros(roi.size(), CV_8UC1);
  d.copyTo(d_blob, mask);
  cv::Mat contrast, grown, interior;
  cv::dilate(d_blob, contrast, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  cv::dilate(mask, grown, cv::Mat());
  cv::erode(mask, interior, cv::Mat(), {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));

  Blob blob;
  cv::Mat half(roi.size(), CV_8UC1, cv::Scalar(0));
  double sx = 0, sy = 0;
  for (int y = 0; y < roi.height; ++y) {
    for (int x = 0; x < roi.width; ++x) {
      if (!grown.at<uchar>(y, x)) continue;
      double w = 1.0;
      if (!interior.at<uchar>(y, x)) {
        const uchar c = contrast.at<uchar>(y, x);
        w = c > 0 ? std::min(1.0, d.at<uchar>(y, x) / static_cast<double>(c)) : 0.0;
      }
      blob.area_px += w;
      sx += w * x;
      sy += w * y;
      if (w >= 0.5) half.at<uchar>(y, x) = 255;
    }
  }
  if (blob.area_px <= 0) return blob;
  const cv::Point at = origin + roi.tl();
  blob.centroid_px = Vec2(sx / blob.area_px + at.x, sy / blob.area_px + at.y);
  const cv::Rect tight = cv::boundingRect(half);
  blob.mask = half(tight).clone();
  blob.box = tight + at;
  return blob;
}

}  // namespace

cv::Rect GrowWindow(const cv::Rect2d& box, double growth, int pad_px, cv::Size frame) {
  const double gx = growth * box.width + pad_px, gy = growth * box.height + pad_px;
  const int x0 = static_cast<int>(std::floor(box.x - gx)),
            y0 = static_cast<int>(std::floor(box.y - gy));
  const int x1 = static_cast<int>(std::ceil(box.x + box.width + gx));
  const int y1 = static_cast<int>(std::ceil(box.y + box.height + gy));
  const cv::Rect inner(1, 1, frame.width - 2, frame.height - 2);
  if (inner.width <= 0 || inner.height <= 0) return {};
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & inner;
}

cv::Mat RowMedianPatch(const cv::Mat& grey, const cv::Rect& window, int width) {
  width = std::max(3, width | 1);
  const int half = width / 2, rank = half;  // the median: `rank` values below it
  cv::Mat out(window.size(), CV_8UC1);
  for (int y = 0; y < window.height; ++y) {
    const uchar* row = grey.ptr<uchar>(window.y + y);
    auto at = [&](int x) { return row[std::clamp(x, 0, grey.cols - 1)]; };
    // Huang's running median: a histogram of the segment, the median m and
    // the count of values below it, updated as the segment slides.
    std::array<int, 256> hist{};
    for (int x = window.x - half; x <= window.x + half; ++x) ++hist[at(x)];
    int m = 0, below = 0;
    while (below + hist[m] <= rank) below += hist[m++];
    uchar* o = out.ptr<uchar>(y);
    for (int i = 0; i < window.width; ++i) {
      if (i > 0) {
        const int gone = at(window.x + i - half - 1), come = at(window.x + i + half);
        --hist[gone];
        ++hist[come];
        below += (come < m) - (gone < m);
        while (below > rank) below -= hist[--m];
        while (below + hist[m] <= rank) below += hist[m++];
      }
      o[i] = static_cast<uchar>(m);
    }
  }
  return out;
}

cv::Mat WarpWindow(const cv::Mat& background_prev, const cv::Matx33d* H, const cv::Rect& window) {
  if (H == nullptr) return background_prev(window).clone();
  const cv::Matx33d shift(1, 0, -window.x, 0, 1, -window.y, 0, 0, 1);
  cv::Mat out;
  cv::warpPerspective(background_prev, out, cv::Mat(shift * *H), window.size(), cv::INTER_LINEAR,
                      cv::BORDER_REPLICATE);
  return out;
}

std::vector<Blob> ExtractBlobs(const cv::Mat& window_grey, const cv::Mat& window_background,
                               cv::Point origin, const BlobOptions& o) {
  cv::Mat diff, mask;
  cv::absdiff(window_grey, window_background, diff);
  cv::threshold(diff, mask, o.threshold, 255, cv::THRESH_BINARY);
  if (o.close_kernel_px > 0) {
    const cv::Mat k =
        cv::getStructuringElement(cv::MORPH_RECT, {o.close_kernel_px, o.close_kernel_px});
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, k);
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<std::pair<int, cv::Rect>> components;  // label c + 1 at index c
  for (int c = 1; c < n; ++c) {
    components.push_back(
        {stats.at<int>(c, cv::CC_STAT_AREA),
         cv::Rect(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                  stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT))});
  }
  std::vector<Blob> blobs;
  for (ComponentGroup& g : GroupComponents(components, window_grey.size(), o.merge_gap_px)) {
    if (g.area < o.min_area_px) continue;
    for (int& m : g.members) ++m;  // to labels
    Blob blob = MakeBlob(diff, labels, g.members, g.box, origin);
    if (!blob.mask.empty() && blob.area_px >= o.min_area_px) blobs.push_back(std::move(blob));
  }
  return blobs;
}

std::vector<ComponentGroup> GroupComponents(const std::vector<std::pair<int, cv::Rect>>& components,
                                            cv::Size window, int merge_gap_px) {
  const int n = static_cast<int>(components.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return components[a].first > components[b].first; });
  std::vector<bool> used(n, false);
  for (int c = 0; c < n; ++c) used[c] = TouchesEdge(components[c].second, window);
  std::vector<ComponentGroup> groups;
  const cv::Size gap(2 * merge_gap_px, 2 * merge_gap_px);
  const cv::Point gap_tl(merge_gap_px, merge_gap_px);
  for (const int seed : order) {
    if (used[seed]) continue;
    used[seed] = true;
    ComponentGroup g{{seed}, components[seed].second, components[seed].first};
    for (bool grew = true; grew;) {
      grew = false;
      for (const int c : order) {
        if (used[c] || ((g.box + gap - gap_tl) & components[c].second).empty()) continue;
        used[c] = true;
        g.members.push_back(c);
        g.box |= components[c].second;
        g.area += components[c].first;
        grew = true;
      }
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

std::vector<std::pair<int, cv::Rect>> ComponentBoxes(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<std::pair<int, cv::Rect>> out;
  for (int c = 1; c < n; ++c) {
    out.push_back(
        {stats.at<int>(c, cv::CC_STAT_AREA),
         cv::Rect(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                  stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT))});
  }
  return out;
}

void PaintFootprint(cv::Mat& frame, const cv::Mat& window_background, const cv::Rect& window,
                    const Blob& blob, int grow_px) {
  const cv::Rect grown =
      (blob.box + cv::Size(2 * grow_px, 2 * grow_px) - cv::Point(grow_px, grow_px)) & window;
  const cv::Rect inside = blob.box & grown;
  if (inside.empty()) return;
  cv::Mat footprint = cv::Mat::zeros(grown.size(), CV_8UC1);
  blob.mask(inside - blob.box.tl()).copyTo(footprint(inside - grown.tl()));
  const int k = 2 * grow_px + 1;
  cv::dilate(footprint, footprint, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
  window_background(grown - window.tl()).copyTo(frame(grown), footprint);
}

}  // namespace uavtb::perception::internal

namespace uavtb::perception {

std::optional<LeaderSilhouette> CutLeaderSilhouette(const cv::Mat& grey, const cv::Mat& background,
                                                    const LeaderMomentsOptions& o,
                                                    const LeaderKernels* kernels) {
  if (grey.empty() || grey.type() != CV_8UC1 || background.size() != grey.size() ||
      background.type() != CV_8UC1) {
    return std::nullopt;
  }
  const internal::BlobOptions blob{o.threshold, o.close_kernel_px, o.min_area_px, o.merge_gap_px};
  std::vector<LeaderSilhouette> blobs =
      kernels != nullptr ? kernels->Blobs(grey, background, {0, 0}, blob)
                         : internal::ExtractBlobs(grey, background, {0, 0}, blob);
  if (blobs.empty()) return std::nullopt;
  return std::move(blobs.front());  // the largest
}

}  // namespace uavtb::perception
