// The leader_moments pipeline's kernels on the DM642 fixed-point C kernels
// (dm642/leader_kernels.h): packing, blobs, components, the subtractors.
// Mean shift: leader_mean_shift.cc; the look-up table: leader_pose_table.cc.
#include "uavtb/perception/dm642/leader_kernels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "bgsub/ego_warp.h"
#include "uavtb/core/frames.h"
#include "uavtb/perception/dm642/bgsub.h"
#include "uavtb/perception/dm642/components.h"
#include "uavtb/perception/dm642/coverage.h"
#include "uavtb/perception/dm642/filters.h"
#include "uavtb/perception/dm642/morphology.h"
#include "uavtb/perception/pipeline/leader_moments_internal.h"

namespace uavtb::perception {
namespace {

// A packed mask (morphology.h's layout) of a CV_8UC1 image.
struct Packed {
  int width = 0, height = 0, words = 0;
  std::vector<uint32_t> bits;
};

Packed Pack(const cv::Mat& mask) {
  Packed p{mask.cols, mask.rows, dm642_mask_words(mask.cols), {}};
  p.bits.assign(static_cast<size_t>(p.words) * p.height, 0);
  for (int y = 0; y < p.height; ++y) {
    dm642_pack_mask_row(mask.ptr<uint8_t>(y), p.width, p.bits.data() + y * p.words);
  }
  return p;
}

void Unpack(const Packed& p, cv::Mat& mask) {
  for (int y = 0; y < p.height; ++y) {
    dm642_unpack_mask_row(p.bits.data() + y * p.words, p.width, mask.ptr<uint8_t>(y));
  }
}

// r 3 x 3 steps of erosion or dilation: a (2r + 1) square, as OpenCV's with
// its default border (the steps compose exactly on a rectangle).
void Steps(Packed& p, int r, bool erode, std::vector<uint32_t>& scratch) {
  scratch.resize(p.bits.size());
  for (int k = 0; k < r; ++k) {
    if (erode) {
      dm642_erode_3x3(p.bits.data(), scratch.data(), p.width, p.height);
    } else {
      dm642_dilate_3x3(p.bits.data(), scratch.data(), p.width, p.height);
    }
    p.bits.swap(scratch);
  }
}

// The runs (those written, each with its component's label) and the
// component boxes of a packed mask.
struct Labelled {
  std::vector<dm642_run> runs;
  std::vector<dm642_box> boxes;
};

Labelled Label(const Packed& p) {
  Labelled l;
  // At most one run per two pixels of a row (a run and a gap), plus one.
  const int max_runs = p.height * (p.width / 2 + 1);
  l.runs.assign(max_runs, dm642_run{0, 0, 0, 0, -1});
  l.boxes.resize(max_runs);
  const int32_t n = dm642_component_boxes(p.bits.data(), p.width, p.height, l.runs.data(), max_runs,
                                          l.boxes.data(), max_runs);
  l.boxes.resize(std::max(n, 0));
  // The kernel writes runs from the first slot on and labels every one.
  size_t used = 0;
  while (n > 0 && used < l.runs.size() && l.runs[used].label >= 0) ++used;
  l.runs.resize(used);
  return l;
}

cv::Rect RectOf(const dm642_box& b) { return {b.x, b.y, b.width, b.height}; }

const std::array<uint32_t, 256>& Reciprocals() {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    dm642_reciprocal_table_q16(t.data());
    return t;
  }();
  return table;
}

// The blob of the components `group` (labels of l.runs): membership over
// the group's box grown by 3 px, then dm642_blob_coverage.
LeaderSilhouette MakeBlob(const cv::Mat& diff, const Labelled& l, const std::vector<int>& group,
                          const cv::Rect& group_box, cv::Point origin) {
  LeaderSilhouette blob;
  const cv::Rect roi = (group_box + cv::Size(6, 6) - cv::Point(3, 3)) & cv::Rect({}, diff.size());
  if (roi.width > 1024 || roi.height > 1024) return blob;  // beyond dm642_blob_coverage's domain
  cv::Mat member(roi.size(), CV_8UC1, cv::Scalar(0));
  std::vector<bool> in_group(l.boxes.size(), false);
  for (const int c : group) in_group[c] = true;
  for (const dm642_run& r : l.runs) {
    if (!in_group[r.label] || r.y < roi.y || r.y >= roi.y + roi.height) continue;
    const int x0 = std::max(r.x0, roi.x), x1 = std::min(r.x1, roi.x + roi.width - 1);
    if (x0 <= x1) member.row(r.y - roi.y).colRange(x0 - roi.x, x1 - roi.x + 1).setTo(255);
  }
  const cv::Mat d = diff(roi).clone();  // rows `roi.width` bytes apart, as member's
  cv::Mat half(roi.size(), CV_8UC1);
  std::vector<uint8_t> scratch(3 * roi.area());
  dm642_coverage cov;
  if (dm642_blob_coverage(d.data, member.data, roi.width, roi.width, roi.height,
                          Reciprocals().data(), half.data, scratch.data(), &cov) != 0 ||
      cov.area_q8 <= 0 || cov.x1 < cov.x0) {
    return blob;
  }
  const cv::Point at = origin + roi.tl();
  blob.area_px = cov.area_q8 / 256.0;
  blob.centroid_px = Vec2(cov.cx_q8 / 256.0 + at.x, cov.cy_q8 / 256.0 + at.y);
  const cv::Rect tight(cov.x0, cov.y0, cov.x1 - cov.x0 + 1, cov.y1 - cov.y0 + 1);
  blob.mask = half(tight).clone();
  blob.box = tight + at;
  return blob;
}

std::vector<LeaderSilhouette> ExtractBlobs(const cv::Mat& window_grey,
                                           const cv::Mat& window_background, cv::Point origin,
                                           const LeaderBlobOptions& o) {
  const cv::Size size = window_grey.size();
  if (size.empty()) return {};
  cv::Mat diff(size, CV_8UC1), mask(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    dm642_abs_difference(window_grey.ptr<uint8_t>(y), window_background.ptr<uint8_t>(y),
                         diff.ptr<uint8_t>(y), size.width);
    dm642_frame_difference(window_grey.ptr<uint8_t>(y), window_background.ptr<uint8_t>(y),
                           mask.ptr<uint8_t>(y), size.width, static_cast<uint8_t>(o.threshold));
  }
  Packed packed = Pack(mask);
  if (o.close_kernel_px > 0) {
    std::vector<uint32_t> scratch;
    const int r = o.close_kernel_px / 2;
    Steps(packed, r, false, scratch);
    Steps(packed, r, true, scratch);
  }
  const Labelled l = Label(packed);
  std::vector<std::pair<int, cv::Rect>> components;
  for (const dm642_box& b : l.boxes) components.push_back({b.area, RectOf(b)});
  std::vector<LeaderSilhouette> blobs;
  for (const internal::ComponentGroup& g :
       internal::GroupComponents(components, size, o.merge_gap_px)) {
    if (g.area < o.min_area_px) continue;
    LeaderSilhouette blob = MakeBlob(diff, l, g.members, g.box, origin);
    if (!blob.mask.empty() && blob.area_px >= o.min_area_px) blobs.push_back(std::move(blob));
  }
  return blobs;
}

// ---- Background subtraction --------------------------------------------

void OpenPacked(cv::Mat& mask, int kernel_px) {
  if (kernel_px <= 0) return;
  Packed p = Pack(mask);
  std::vector<uint32_t> scratch;
  Steps(p, kernel_px / 2, true, scratch);
  Steps(p, kernel_px / 2, false, scratch);
  Unpack(p, mask);
}

class Dm642ApproxMedian final : public BackgroundSubtractor {
 public:
  explicit Dm642ApproxMedian(const ApproxMedianOptions& o) : opt_(o) {}

  cv::Mat Apply(const cv::Mat& grey, const cv::Matx33d* H) override {
    if (!detail::UsableGrey(grey)) return {};
    cv::Mat& mask = detail::OwnedMask(mask_, grey.size());
    if (background_.size() != grey.size() || (H && !detail::UsableHomography(*H))) {
      grey.copyTo(background_);
      frames_ = 1;
      mask.setTo(0);
      return mask;
    }
    if (H) detail::WarpModel8u(grey, *H, background_, scratch_, no_history_);
    const bool update = frames_ % opt_.update_every_n_frames == 0;
    const auto t = static_cast<uint8_t>(opt_.threshold);
    for (int r = 0; r < grey.rows; ++r) {
      if (update) {
        dm642_approx_median_step(grey.ptr<uint8_t>(r), background_.ptr<uint8_t>(r),
                                 mask.ptr<uint8_t>(r), grey.cols, t);
      } else {
        dm642_frame_difference(grey.ptr<uint8_t>(r), background_.ptr<uint8_t>(r),
                               mask.ptr<uint8_t>(r), grey.cols, t);
      }
    }
    ++frames_;
    OpenPacked(mask, opt_.open_kernel_px);
    return mask;
  }
  cv::Mat BackgroundImage() const override { return background_.clone(); }
  void Reset() override { background_.release(); }

 private:
  ApproxMedianOptions opt_;
  cv::Mat background_;
  long long frames_ = 0;
  cv::Mat mask_, scratch_, no_history_;
};

class Dm642FrameDifference final : public BackgroundSubtractor {
 public:
  explicit Dm642FrameDifference(const FrameDifferenceOptions& o) : opt_(o) {}

  cv::Mat Apply(const cv::Mat& grey, const cv::Matx33d* H) override {
    if (!detail::UsableGrey(grey)) return {};
    cv::Mat& mask = detail::OwnedMask(mask_, grey.size());
    if (prev_.size() != grey.size() || (H && !detail::UsableHomography(*H))) {
      mask.setTo(0);
    } else {
      if (H) detail::WarpModel8u(grey, *H, prev_, scratch_, no_history_);
      for (int r = 0; r < grey.rows; ++r) {
        dm642_frame_difference(grey.ptr<uint8_t>(r), prev_.ptr<uint8_t>(r), mask.ptr<uint8_t>(r),
                               grey.cols, static_cast<uint8_t>(opt_.threshold));
      }
      OpenPacked(mask, opt_.open_kernel_px);
    }
    grey.copyTo(prev_);
    return mask;
  }
  cv::Mat BackgroundImage() const override { return prev_.clone(); }
  void Reset() override { prev_.release(); }

 private:
  FrameDifferenceOptions opt_;
  cv::Mat prev_;
  cv::Mat mask_, scratch_, no_history_;
};

// ---- The kernels ---------------------------------------------------------

class Dm642Kernels final : public LeaderKernels {
 public:
  const char* name() const override { return "dm642"; }
  std::unique_ptr<BackgroundSubtractor> Subtractor(const LeaderMomentsOptions& o) const override {
    switch (o.bgsub) {
      case BgsubMethod::kFrameDifference:
        return CreateDm642FrameDifference(o.frame_difference);
      case BgsubMethod::kApproxMedian:
        return CreateDm642ApproxMedian(o.approx_median);
      case BgsubMethod::kMixtureOfGaussians:
        break;
    }
    return nullptr;
  }
  std::vector<LeaderSilhouette> Blobs(const cv::Mat& window_grey, const cv::Mat& window_background,
                                      cv::Point origin, const LeaderBlobOptions& o) const override {
    return ExtractBlobs(window_grey, window_background, origin, o);
  }
  std::vector<std::pair<int, cv::Rect>> Components(const cv::Mat& mask) const override {
    std::vector<std::pair<int, cv::Rect>> out;
    if (mask.empty()) return out;
    const Labelled l = Label(Pack(mask));
    for (const dm642_box& b : l.boxes) out.push_back({b.area, RectOf(b)});
    return out;
  }
  StatusOr<std::unique_ptr<MeanShiftTracker>> MeanShift(
      const MeanShiftTrackerOptions& o) const override {
    return CreateDm642MeanShiftTracker(o);
  }
  // IMGLIB's 3 x 3 median (filters.h), the first and last rows and columns
  // copied. The median of nine samples of white Gaussian noise keeps
  // sqrt(pi / 18) = 0.42 of its deviation.
  cv::Mat Prefilter(const cv::Mat& grey, double /*sigma*/, const NoiseAdaptOptions& /*adapt*/,
                    double* residual_ratio) const override {
    cv::Mat out = grey.clone();
    for (int y = 1; y + 1 < grey.rows; ++y) {
      dm642_median_3x3_line(grey.ptr<dm642_u8>(y - 1), grey.ptr<dm642_u8>(y),
                            grey.ptr<dm642_u8>(y + 1), out.ptr<dm642_u8>(y), grey.cols);
      out.at<uchar>(y, 0) = grey.at<uchar>(y, 0);
      out.at<uchar>(y, grey.cols - 1) = grey.at<uchar>(y, grey.cols - 1);
    }
    *residual_ratio = std::sqrt(kPi / 18.0);
    return out;
  }
};

}  // namespace

std::shared_ptr<const LeaderKernels> Dm642LeaderKernels() {
  static const auto kernels = std::make_shared<const Dm642Kernels>();
  return kernels;
}

std::unique_ptr<BackgroundSubtractor> CreateDm642ApproxMedian(const ApproxMedianOptions& options) {
  return std::make_unique<Dm642ApproxMedian>(options);
}

std::unique_ptr<BackgroundSubtractor> CreateDm642FrameDifference(
    const FrameDifferenceOptions& options) {
  return std::make_unique<Dm642FrameDifference>(options);
}

}  // namespace uavtb::perception
