// Colour-blob detector: HSV box threshold -> optional closing -> connected
// components -> single-linkage merge of nearby components -> area filter ->
// sub-pixel horizontal edges (detect/subpixel_extent.h).
//
// Only the bounding rectangle of the thresholded pixels goes through the
// closing and the labelling, so a frame with no target colour (sky, ground,
// a blacked-out camera) costs one colour conversion, one threshold and one
// pixel count.
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "detect/subpixel_extent.h"
#include "uavtb/perception/detect/detector.h"

namespace uavtb::perception {
namespace {

Status CheckRange(const char* name_min, int lo, const char* name_max, int hi, int limit) {
  if (lo < 0 || hi > limit || lo > hi) {
    return Status::Error(std::string("color_blob: need 0 <= ") + name_min + " <= " + name_max +
                         " <= " + std::to_string(limit) + ", got " + name_min + "=" +
                         std::to_string(lo) + ", " + name_max + "=" + std::to_string(hi));
  }
  return Status::Ok();
}

// Pixels of empty space between two boxes along x and y (0 when they touch or
// overlap); blobs are merged when the larger of the two is <= merge_gap_px.
int BoxGapPx(const cv::Rect& a, const cv::Rect& b) {
  const int gap_x = std::max(a.x, b.x) - std::min(a.x + a.width, b.x + b.width);
  const int gap_y = std::max(a.y, b.y) - std::min(a.y + a.height, b.y + b.height);
  return std::max({gap_x, gap_y, 0});
}

// Union-find over component indices (path halving).
int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

struct Blob {
  cv::Rect box;  // pixel-index bounds (cv::Rect convention)
  double area_px = 0;
  Vec2 sum_px = Vec2::Zero();  // area-weighted sum of pixel centres
};

class ColorBlobDetector final : public Detector {
 public:
  explicit ColorBlobDetector(const ColorBlobOptions& options) : opt_(options) {
    if (opt_.morph_kernel_px > 0) {
      kernel_ = cv::getStructuringElement(cv::MORPH_RECT,
                                          cv::Size(opt_.morph_kernel_px, opt_.morph_kernel_px));
    }
  }

  Detections Detect(const render::Frame& frame) override {
    if (!frame.valid || frame.image.empty() || frame.image.type() != CV_8UC3) return {};
    cv::cvtColor(frame.image, hsv_, cv::COLOR_BGR2HSV);
    cv::inRange(hsv_, cv::Scalar(opt_.h_min, opt_.s_min, opt_.v_min),
                cv::Scalar(opt_.h_max, opt_.s_max, opt_.v_max), mask_);
    if (cv::countNonZero(mask_) == 0) return {};

    // Work only where the target colour is, padded so the closing sees the
    // same neighbourhood it would on the full frame.
    const int pad = std::max(opt_.morph_kernel_px, 1);
    cv::Rect roi = cv::boundingRect(mask_);
    roi = cv::Rect(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad) &
          cv::Rect(0, 0, mask_.cols, mask_.rows);
    closed_.create(mask_.size(), CV_8UC1);
    closed_.setTo(0);
    cv::Mat closed_roi = closed_(roi);
    if (kernel_.empty()) {
      mask_(roi).copyTo(closed_roi);
    } else {
      cv::morphologyEx(mask_(roi), closed_roi, cv::MORPH_CLOSE, kernel_);
    }

    const int n =
        cv::connectedComponentsWithStats(closed_roi, labels_, stats_, centroids_, 8, CV_32S);
    return MergeAndScore(Components(n, roi.tl()), frame.image);
  }

 private:
  // Component statistics in full-frame pixel coordinates, label 0 (background)
  // excluded. Pathological masks (thousands of specks) keep only the largest
  // kMaxBlobs so the quadratic merge stays bounded.
  std::vector<Blob> Components(int n, cv::Point offset) const {
    constexpr int kMaxBlobs = 256;
    std::vector<Blob> blobs;
    blobs.reserve(n > 1 ? n - 1 : 0);
    for (int i = 1; i < n; ++i) {
      Blob b;
      b.box = cv::Rect(stats_.at<int>(i, cv::CC_STAT_LEFT) + offset.x,
                       stats_.at<int>(i, cv::CC_STAT_TOP) + offset.y,
                       stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT));
      b.area_px = stats_.at<int>(i, cv::CC_STAT_AREA);
      const Vec2 c(centroids_.at<double>(i, 0) + offset.x, centroids_.at<double>(i, 1) + offset.y);
      b.sum_px = c * b.area_px;
      blobs.push_back(b);
    }
    if (static_cast<int>(blobs.size()) > kMaxBlobs) {
      std::partial_sort(blobs.begin(), blobs.begin() + kMaxBlobs, blobs.end(),
                        [](const Blob& a, const Blob& b) { return a.area_px > b.area_px; });
      blobs.resize(kMaxBlobs);
    }
    return blobs;
  }

  // Single-linkage grouping: components closer than merge_gap_px belong to one
  // object (transitively), so a vehicle whose rotors separate at range stays
  // one detection. The area filter applies to the merged group.
  Detections MergeAndScore(const std::vector<Blob>& blobs, const cv::Mat& bgr) const {
    const int n = static_cast<int>(blobs.size());
    std::vector<int> parent(n);
    for (int i = 0; i < n; ++i) parent[i] = i;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (BoxGapPx(blobs[i].box, blobs[j].box) <= opt_.merge_gap_px) {
          parent[FindRoot(parent, i)] = FindRoot(parent, j);
        }
      }
    }
    std::vector<Blob> groups(n);
    std::vector<bool> used(n, false);
    for (int i = 0; i < n; ++i) {
      const int r = FindRoot(parent, i);
      Blob& g = groups[r];
      g.box = used[r] ? (g.box | blobs[i].box) : blobs[i].box;
      g.area_px += blobs[i].area_px;
      g.sum_px += blobs[i].sum_px;
      used[r] = true;
    }

    Detections out;
    for (int r = 0; r < n; ++r) {
      if (!used[r] || groups[r].area_px < opt_.min_area_px) continue;
      const Blob& g = groups[r];
      Detection d;
      // Integer bounds to continuous edges (pixel i covers [i - 0.5, i + 0.5]).
      d.box = cv::Rect2d(g.box.x - 0.5, g.box.y - 0.5, g.box.width, g.box.height);
      if (opt_.subpixel_edges) {
        if (auto u = detail::SubpixelExtentX(bgr, mask_, closed_, g.box, opt_.edge_level)) {
          d.box.x = u->x();
          d.box.width = u->y() - u->x();
        }
      }
      d.area_px = g.area_px;
      d.centroid_px = g.sum_px / g.area_px;
      // Heuristic confidence: fill ratio of the box, discounted for blobs
      // near the minimum size (half weight at min_area_px).
      const double fill = g.area_px / static_cast<double>(g.box.area());
      d.score = std::clamp(fill, 0.0, 1.0) * g.area_px / (g.area_px + opt_.min_area_px);
      out.push_back(d);
    }
    std::sort(out.begin(), out.end(),
              [](const Detection& a, const Detection& b) { return a.area_px > b.area_px; });
    return out;
  }

  ColorBlobOptions opt_;
  cv::Mat kernel_;
  // Buffers reused across frames (no allocation in steady state).
  cv::Mat hsv_, mask_, closed_, labels_, stats_, centroids_;
};

}  // namespace

Status ColorBlobOptions::Validate() const {
  if (Status s = CheckRange("h_min", h_min, "h_max", h_max, 179); !s.ok()) return s;
  if (Status s = CheckRange("s_min", s_min, "s_max", s_max, 255); !s.ok()) return s;
  if (Status s = CheckRange("v_min", v_min, "v_max", v_max, 255); !s.ok()) return s;
  if (min_area_px < 1) {
    return Status::Error("color_blob: min_area_px must be >= 1, got " +
                         std::to_string(min_area_px));
  }
  if (morph_kernel_px < 0 || morph_kernel_px > 31) {
    return Status::Error("color_blob: morph_kernel_px must be in [0, 31] (0 disables), got " +
                         std::to_string(morph_kernel_px));
  }
  if (!(edge_level > 0 && edge_level < 1)) {
    return Status::Error("color_blob: edge_level must be in (0, 1), got " +
                         std::to_string(edge_level));
  }
  if (merge_gap_px < 0 || merge_gap_px > 100) {
    return Status::Error("color_blob: merge_gap_px must be in [0, 100], got " +
                         std::to_string(merge_gap_px));
  }
  return Status::Ok();
}

std::unique_ptr<Detector> CreateColorBlobDetector(const ColorBlobOptions& options) {
  return std::make_unique<ColorBlobDetector>(options);
}

}  // namespace uavtb::perception
