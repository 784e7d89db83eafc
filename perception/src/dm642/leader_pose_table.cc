// The DM642 look-up table of the leader pipeline (dm642/leader_kernels.h):
// Q15 Zernike magnitudes, integer distances, the kernels' tilt and scale.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/dm642/morphology.h"
#include "uavtb/perception/dm642/zernike.h"

namespace uavtb::perception {
namespace {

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

// The silhouette's box: |Z_nl| of it whole (the Zernike kernel takes up to
// 1024 px a side), the tilt from it decimated into the order-2 moments'
// 256 x 256 domain when larger (dm642_decimate_mask; a tilt is scale
// invariant), the area at full resolution. Boxes beyond 1024 px are
// decimated for the magnitudes too. nullopt: no mask, nothing set, no
// extent.
cv::Mat Decimated(const cv::Mat& roi, int max_side) {
  const int factor = (std::max(roi.cols, roi.rows) + max_side - 1) / max_side;
  if (factor <= 1) return roi;
  cv::Mat out(roi.rows / factor, roi.cols / factor, CV_8UC1);
  if (out.empty() || dm642_decimate_mask(roi.data, static_cast<int32_t>(roi.step), roi.cols,
                                         roi.rows, factor, out.data,
                                         static_cast<int32_t>(out.step)) != 0) {
    return {};
  }
  return out;
}

std::optional<Measured> Measure(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) return std::nullopt;
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return std::nullopt;
  const cv::Mat roi = mask(box);
  Measured m;
  m.area = cv::countNonZero(roi);
  const cv::Mat small = Decimated(roi, DM642_MAX_SIDE_BINARY);
  const cv::Mat zernike = Decimated(roi, DM642_ZERNIKE_MAX_SIDE);
  if (small.empty() || zernike.empty()) return std::nullopt;
  dm642_raw_moments raw;
  if (dm642_raw_moments_u8(small.data, static_cast<int32_t>(small.step), small.cols, small.rows,
                           DM642_WEIGHT_BINARY, &raw) != 0 ||
      dm642_central_moments_from_raw(&raw, &m.central) != 0 ||
      m.central.mu20 + m.central.mu02 <= 0) {
    return std::nullopt;
  }
  std::vector<uint32_t> grid(DM642_ZERNIKE_GRID * DM642_ZERNIKE_GRID);
  if (dm642_zernike_magnitudes_q15(zernike.data, static_cast<int32_t>(zernike.step), zernike.cols,
                                   zernike.rows, &ZernikeTables(), grid.data(),
                                   m.z.data()) != 0) {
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
