// The leader_moments pipeline's kernels on the DM642 fixed-point C kernels
// (dm642/leader_kernels.h).
#include "uavtb/perception/dm642/leader_kernels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bgsub/ego_warp.h"
#include "uavtb/perception/dm642/bgsub.h"
#include "uavtb/perception/dm642/components.h"
#include "uavtb/perception/dm642/coverage.h"
#include "uavtb/perception/dm642/mean_shift.h"
#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/dm642/morphology.h"
#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/perception/moments/moments.h"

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

bool TouchesEdge(const cv::Rect& r, cv::Size window) {
  return r.x <= 0 || r.y <= 0 || r.x + r.width >= window.width || r.y + r.height >= window.height;
}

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
LeaderSilhouette MakeBlob(const cv::Mat& diff, const Labelled& l,
                          const std::vector<int>& group, const cv::Rect& group_box,
                          cv::Point origin) {
  LeaderSilhouette blob;
  const cv::Rect roi =
      (group_box + cv::Size(6, 6) - cv::Point(3, 3)) & cv::Rect({}, diff.size());
  if (roi.width > 256 || roi.height > 256) return blob;  // beyond the kernel's domain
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
  const int n = static_cast<int>(l.boxes.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return l.boxes[a].area > l.boxes[b].area; });
  std::vector<bool> used(n, false);
  for (int c = 0; c < n; ++c) used[c] = TouchesEdge(RectOf(l.boxes[c]), size);
  std::vector<LeaderSilhouette> blobs;
  const cv::Size gap(2 * o.merge_gap_px, 2 * o.merge_gap_px);
  const cv::Point gap_tl(o.merge_gap_px, o.merge_gap_px);
  for (const int seed : order) {
    if (used[seed]) continue;
    used[seed] = true;
    std::vector<int> group = {seed};
    cv::Rect box = RectOf(l.boxes[seed]);
    int area = l.boxes[seed].area;
    for (bool grew = true; grew;) {
      grew = false;
      for (const int c : order) {
        if (used[c] || ((box + gap - gap_tl) & RectOf(l.boxes[c])).empty()) continue;
        used[c] = true;
        group.push_back(c);
        box |= RectOf(l.boxes[c]);
        area += l.boxes[c].area;
        grew = true;
      }
    }
    if (area < o.min_area_px) continue;
    LeaderSilhouette blob = MakeBlob(diff, l, group, box, origin);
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

// ---- Mean shift ----------------------------------------------------------

// The float tracker's features (mean_shift_tracker.cc): grey levels of a
// CV_8UC1 frame; for a colour frame OpenCV's 8-bit HSV (the capture's
// colour conversion, integer), the hue scaled to 0..255 by h 256 / 180 so
// that 256 >> bin_shift bins are the float tracker's bins over 0..180, and
// the usable pixels (saturation >= min_saturation, value in [min_value,
// max_value]) as a 0x00 / 0xFF plane.
struct Features {
  cv::Mat feature, usable;  // usable empty for grey frames
};

class Dm642MeanShift final : public MeanShiftTracker {
 public:
  Dm642MeanShift(const MeanShiftTrackerOptions& o, int bin_shift) : opt_(o), bin_shift_(bin_shift) {
    for (int h = 0; h < 256; ++h) hue_lut_.at<uchar>(h) = static_cast<uchar>(std::min(h, 179) * 256 / 180);
  }

  Status Init(const cv::Mat& frame, const cv::Rect& box) override {
    if (frame.empty() || (frame.type() != CV_8UC1 && frame.type() != CV_8UC3)) {
      return Status::Error("dm642 mean shift: Init needs a CV_8UC1 or CV_8UC3 frame");
    }
    const cv::Rect clipped = box & cv::Rect(0, 0, frame.cols, frame.rows);
    if (clipped.empty()) return Status::Error("dm642 mean shift: the box does not overlap the frame");
    const Features f = Compute(frame(clipped));
    const int32_t r = dm642_mean_shift_init_masked(
        f.feature.data, f.usable.empty() ? nullptr : f.usable.data,
        static_cast<int32_t>(f.feature.step), clipped.width, clipped.height,
        {0, 0, clipped.width, clipped.height}, bin_shift_, &model_);
    if (r == DM642_ERR_EMPTY) {
      return Status::Error(
          "dm642 mean shift: no pixel in the box has a usable hue (saturation or value too low)");
    }
    if (r != 0) return Status::Error("dm642 mean shift: the box has more than 65536 pixels");
    type_ = frame.type();
    size_ = frame.size();
    last_ = {clipped, 1.0, 0, MeanShiftState::kTracking};
    return Status::Ok();
  }

  MeanShiftResult Update(const cv::Mat& frame) override {
    last_.iterations = 0;
    if (last_.state != MeanShiftState::kTracking || frame.type() != type_ ||
        frame.size() != size_) {
      return last_;
    }
    // As the float tracker: the features of the region the window can
    // reach in max_iterations steps (each moves it by at most half its size).
    const cv::Rect& box = last_.box;
    const int grow_x = opt_.max_iterations * (box.width / 2 + 1);
    const int grow_y = opt_.max_iterations * (box.height / 2 + 1);
    const cv::Rect region = cv::Rect(box.x - grow_x, box.y - grow_y, box.width + 2 * grow_x,
                                     box.height + 2 * grow_y) &
                            cv::Rect(0, 0, frame.cols, frame.rows);
    const Features f = Compute(frame(region));
    const cv::Rect local = box - region.tl();
    dm642_rect window{local.x, local.y, local.width, local.height};
    int32_t rho_q15 = 0;
    const int32_t it = dm642_mean_shift_track_masked(
        f.feature.data, f.usable.empty() ? nullptr : f.usable.data,
        static_cast<int32_t>(f.feature.step), region.width, region.height, &model_,
        opt_.max_iterations, &window, &rho_q15);
    last_.iterations = it;
    last_.box = cv::Rect(window.x, window.y, window.width, window.height) + region.tl();
    last_.similarity = rho_q15 / 32768.0;
    if (last_.similarity < opt_.lost_similarity) last_.state = MeanShiftState::kLost;
    return last_;
  }

  MeanShiftState state() const override { return last_.state; }

 private:
  // Continuous planes (one stride for both).
  Features Compute(const cv::Mat& image) const {
    Features f;
    if (image.type() == CV_8UC1) {
      f.feature = image.clone();
      return f;
    }
    cv::Mat hsv, hue;
    cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
    cv::inRange(hsv, cv::Scalar(0, opt_.min_saturation, opt_.min_value),
                cv::Scalar(180, 255, opt_.max_value), f.usable);
    cv::extractChannel(hsv, hue, 0);
    cv::LUT(hue, hue_lut_, f.feature);
    return f;
  }

  MeanShiftTrackerOptions opt_;
  int bin_shift_;
  cv::Mat hue_lut_ = cv::Mat(1, 256, CV_8UC1);
  dm642_mean_shift_model model_{};
  int type_ = -1;
  cv::Size size_;
  MeanShiftResult last_;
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
};

// ---- The look-up table ---------------------------------------------------

const dm642_zernike_tables& ZernikeTables() {
  static const auto tables = [] {
    auto t = std::make_unique<dm642_zernike_tables>();
    dm642_zernike_build_tables(t.get());
    return t;
  }();
  return *tables;
}

// A silhouette measured by the kernels: |Z_nl| in Q15, its central moments
// (for the tilt) and its full-resolution area.
struct Measured {
  std::array<int32_t, DM642_ZERNIKE_MOMENTS> z{};
  dm642_central_moments central{};
  int32_t area = 0;
};

// The silhouette's box, decimated into the moments' 256 x 256 domain when
// larger (the magnitudes and the tilt are scale invariant; the area stays
// the full-resolution one). nullopt: no mask, nothing set, no extent.
std::optional<Measured> Measure(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) return std::nullopt;
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return std::nullopt;
  const cv::Mat roi = mask(box);
  Measured m;
  m.area = cv::countNonZero(roi);
  const int factor =
      (std::max(box.width, box.height) + DM642_MAX_SIDE_BINARY - 1) / DM642_MAX_SIDE_BINARY;
  cv::Mat region = roi;
  if (factor > 1) {
    region.create(box.height / factor, box.width / factor, CV_8UC1);
    if (region.empty() ||
        dm642_decimate_mask(roi.data, static_cast<int32_t>(roi.step), roi.cols, roi.rows, factor,
                            region.data, static_cast<int32_t>(region.step)) != 0) {
      return std::nullopt;
    }
  }
  dm642_raw_moments raw;
  if (dm642_raw_moments_u8(region.data, static_cast<int32_t>(region.step), region.cols,
                           region.rows, DM642_WEIGHT_BINARY, &raw) != 0 ||
      dm642_central_moments_from_raw(&raw, &m.central) != 0 ||
      m.central.mu20 + m.central.mu02 <= 0) {
    return std::nullopt;
  }
  std::vector<uint32_t> grid(DM642_ZERNIKE_GRID * DM642_ZERNIKE_GRID);
  if (dm642_zernike_magnitudes_q15(region.data, static_cast<int32_t>(region.step), region.cols,
                                   region.rows, &ZernikeTables(), grid.data(), m.z.data()) != 0) {
    return std::nullopt;
  }
  return m;
}

class Dm642PoseTable final : public PoseTable {
 public:
  // Entries rounded from a float table's.
  explicit Dm642PoseTable(const PoseTable& base)
      : options_(base.options()), signature_(base.signature()), entries_(base.entries()) {
    for (const PoseEntry& e : entries_) Keep(e, nullptr);
  }
  // Empty, filled by Add through the kernels.
  Dm642PoseTable(const PoseTableOptions& options, MomentSignature signature)
      : options_(options), signature_(std::move(signature)) {}

  // The entry of `mask` as the kernels measure it: the Q15 magnitudes (kept
  // as they are; entries() shows them / 2^15), the kernel's tilt and the
  // mask's area.
  Status Add(int object_index, const PoseAngles& angles, const cv::Mat& mask) override {
    if (object_index < 0) return Status::Error("dm642 pose table: negative object index");
    const std::optional<Measured> m = Measure(mask);
    if (!m) return Status::Error("dm642 pose table: the mask has no extent the kernels can measure");
    PoseEntry e;
    e.object_index = object_index;
    e.angles = angles;
    for (size_t j = 0; j < signature_.size(); ++j) e.signature.push_back(m->z[j] / 32768.0);
    e.theta_rad = dm642_tilt_q30(&m->central) / 1073741824.0;
    e.m00 = m->area;
    entries_.push_back(e);
    Keep(entries_.back(), m->z.data());
    return Status::Ok();
  }
  Status AddEntry(PoseEntry) override {
    return Status::Error("dm642 pose table: entries come from masks (Add) or a float table");
  }

  PoseEstimate Lookup(const cv::Mat& mask, int object_index) const override {
    PoseEstimate best;
    const std::optional<Measured> m = Measure(mask);
    if (!m) return best;
    const int moments = static_cast<int>(signature_.size());
    int64_t best_sq = 0;
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (object_index != kAnyObject && entries_[i].object_index != object_index) continue;
      const int32_t* e = q15_.data() + i * moments;
      int64_t sq = 0;  // < 49 x 2^32: a 40-bit sum on the board
      for (int j = 0; j < moments; ++j) {
        const int64_t d = m->z[j] - e[j];
        sq += d * d;
      }
      if (!best.found || sq < best_sq) {
        best.found = true;
        best.entry = i;
        best_sq = sq;
      }
    }
    if (!best.found) return best;
    const PoseEntry& e = entries_[best.entry];
    best.distance = std::sqrt(static_cast<double>(best_sq)) / 32768.0;
    best.object_index = e.object_index;
    best.angles = e.angles;
    best.tilt_rad = dm642_tilt_q30(&m->central) / 1073741824.0;
    best.in_plane_rad = InPlaneRotationRad(best.tilt_rad, e.theta_rad);
    dm642_uq16_16 scale = 0;
    dm642_scale_ratio_uq16(m00_[best.entry], m->area, &scale);
    best.scale = scale / 65536.0;
    best.range_m = RangeFromScale(options_.reference_range_m, best.scale);
    return best;
  }

  const std::vector<PoseEntry>& entries() const override { return entries_; }
  const PoseTableOptions& options() const override { return options_; }
  const MomentSignature& signature() const override { return signature_; }

 private:
  // The entry's Q15 vector (the kernel's, or its float vector rounded) and
  // its m00 rounded to a pixel.
  void Keep(const PoseEntry& e, const int32_t* z) {
    for (size_t j = 0; j < signature_.size(); ++j) {
      q15_.push_back(z != nullptr ? z[j]
                                  : static_cast<int32_t>(std::lround(e.signature[j] * 32768.0)));
    }
    m00_.push_back(static_cast<int32_t>(std::lround(e.m00)));
  }

  PoseTableOptions options_;
  MomentSignature signature_;
  std::vector<PoseEntry> entries_;
  std::vector<int32_t> q15_;  // entries x signature size
  std::vector<int32_t> m00_;
};

// The options the kernels can look up with, or the error naming the rest.
Status CheckDm642Options(const PoseTableOptions& options) {
  const MomentSignatureOptions& s = options.signature;
  const ZernikeOptions& z = s.vector.zernike;
  if (s.kind != MomentKind::kZernike || z.max_order > DM642_ZERNIKE_MAX_ORDER ||
      z.radius_scale != 2.5 || z.grid_size != DM642_ZERNIKE_GRID) {
    return Status::Error(
        "dm642 pose table: the kernels need Zernike magnitudes of order <= 12 with radius_scale "
        "2.5 and grid_size 64 (this table: " +
        std::string(s.kind == MomentKind::kZernike ? "Zernike" : "not Zernike") + ", order " +
        std::to_string(z.max_order) + ", radius_scale " + FormatNumber(z.radius_scale) +
        ", grid_size " + std::to_string(z.grid_size) + ")");
  }
  return Status::Ok();
}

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

StatusOr<std::unique_ptr<MeanShiftTracker>> CreateDm642MeanShiftTracker(
    const MeanShiftTrackerOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  int shift = 0;
  while (shift <= 8 && (256 >> shift) != options.bins) ++shift;
  if (shift > 8 || (256 >> shift) << shift != 256) {
    return Status::Error("dm642 mean shift: bins must be a power of two in [2, 256], got " +
                         std::to_string(options.bins));
  }
  return std::unique_ptr<MeanShiftTracker>(std::make_unique<Dm642MeanShift>(options, shift));
}

StatusOr<std::shared_ptr<const PoseTable>> CreateDm642PoseTable(
    std::shared_ptr<const PoseTable> table) {
  if (!table) return Status::Error("dm642 pose table: no table");
  if (Status st = CheckDm642Options(table->options()); !st.ok()) return st;
  for (const PoseEntry& e : table->entries()) {
    if (!(e.m00 >= 0.5 && e.m00 < (1 << 22))) {
      return Status::Error("dm642 pose table: an entry's m00 is outside [0.5, 2^22)");
    }
  }
  return std::shared_ptr<const PoseTable>(std::make_shared<Dm642PoseTable>(*table));
}

StatusOr<std::unique_ptr<PoseTable>> CreateEmptyDm642PoseTable(const PoseTableOptions& options) {
  if (Status st = options.Validate(); !st.ok()) return st;
  if (Status st = CheckDm642Options(options); !st.ok()) return st;
  auto signature = MomentSignature::Create(options.signature);
  if (!signature.ok()) return signature.status();
  return std::unique_ptr<PoseTable>(
      std::make_unique<Dm642PoseTable>(options, std::move(signature).value()));
}

}  // namespace uavtb::perception
