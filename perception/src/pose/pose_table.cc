// A linear scan: 1331 entries of 36 values per object is about 50 000
// multiply-adds, a few tens of microseconds, far below the moments' cost.
#include "uavtb/perception/pose/pose_table.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

constexpr const char* kName = "pose_table";

bool AllFinite(const PoseEntry& e) {
  for (const double v : e.signature) {
    if (!std::isfinite(v)) return false;
  }
  return std::isfinite(e.angles.pitch_deg) && std::isfinite(e.angles.yaw_deg) &&
         std::isfinite(e.angles.roll_deg) && std::isfinite(e.theta_rad) && std::isfinite(e.m00);
}

class LinearPoseTable final : public PoseTable {
 public:
  LinearPoseTable(const PoseTableOptions& options, MomentSignature signature)
      : options_(options), signature_(std::move(signature)) {}

  Status Add(int object_index, const PoseAngles& angles, const cv::Mat& mask) override {
    const Moments m = ComputeMoments(mask);
    if (!MaskHasExtent(m)) {
      return Status::Error(std::string(kName) + ": the mask of object " +
                           std::to_string(object_index) +
                           " has no foreground extent (empty, one pixel, or not CV_8UC1)");
    }
    return AddEntry(
        {object_index, angles, signature_.Compute(mask), PrincipalAxisAngleRad(m), m.m00});
  }

  Status AddEntry(PoseEntry entry) override {
    if (entry.object_index < 0) {
      return Status::Error(std::string(kName) + ": object_index must be >= 0, got " +
                           std::to_string(entry.object_index));
    }
    if (entry.signature.size() != signature_.size()) {
      return Status::Error(std::string(kName) + ": signature has " +
                           std::to_string(entry.signature.size()) + " values, the options give " +
                           std::to_string(signature_.size()));
    }
    if (!AllFinite(entry)) return Status::Error(std::string(kName) + ": non-finite value in entry");
    if (!(entry.m00 > 0)) {
      return Status::Error(std::string(kName) + ": m00 must be > 0, got " +
                           FormatNumber(entry.m00));
    }
    if (!(entry.theta_rad > -std::numbers::pi / 2 && entry.theta_rad <= std::numbers::pi / 2)) {
      return Status::Error(std::string(kName) + ": theta must be in (-pi/2, pi/2] rad, got " +
                           FormatNumber(entry.theta_rad));
    }
    entries_.push_back(std::move(entry));
    return Status::Ok();
  }

  PoseEstimate Lookup(const cv::Mat& mask, int object_index) const override {
    PoseEstimate best;
    const Moments m = ComputeMoments(mask);
    if (!MaskHasExtent(m)) return best;
    const std::vector<double> query = signature_.Compute(mask);
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (object_index != kAnyObject && entries_[i].object_index != object_index) continue;
      const double d = SignatureDistance(query, entries_[i].signature);
      if (d < best.distance) {
        best.found = true;
        best.entry = i;
        best.distance = d;
      }
    }
    if (!best.found) return best;
    const PoseEntry& e = entries_[best.entry];
    best.object_index = e.object_index;
    best.angles = e.angles;
    best.tilt_rad = PrincipalAxisAngleRad(m);
    best.in_plane_rad = InPlaneRotationRad(best.tilt_rad, e.theta_rad);
    best.scale = e.m00 / m.m00;
    best.range_m = RangeFromScale(options_.reference_range_m, best.scale);
    return best;
  }

  const std::vector<PoseEntry>& entries() const override { return entries_; }
  const PoseTableOptions& options() const override { return options_; }
  const MomentSignature& signature() const override { return signature_; }

 private:
  PoseTableOptions options_;
  MomentSignature signature_;
  std::vector<PoseEntry> entries_;
};

}  // namespace

std::vector<double> GridAnglesDeg(const PoseGrid& grid) {
  std::vector<double> angles;
  angles.reserve(grid.count > 0 ? grid.count : 0);
  for (int k = 0; k < grid.count; ++k) angles.push_back(grid.first_deg + k * grid.step_deg);
  return angles;
}

std::vector<PoseAngles> GridPoses(const PoseGrid& grid) {
  const std::vector<double> angles = GridAnglesDeg(grid);
  std::vector<PoseAngles> poses;
  poses.reserve(angles.size() * angles.size() * angles.size());
  for (const double pitch : angles) {
    for (const double yaw : angles) {
      for (const double roll : angles) poses.push_back({pitch, yaw, roll});
    }
  }
  return poses;
}

Status PoseTableOptions::Validate() const {
  if (!(reference_range_m >= 0 && std::isfinite(reference_range_m))) {
    return Status::Error(std::string(kName) +
                         ": reference_range_m must be >= 0 (0: unknown), got " +
                         FormatNumber(reference_range_m));
  }
  return signature.Validate();
}

StatusOr<std::unique_ptr<PoseTable>> CreatePoseTable(const PoseTableOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  StatusOr<MomentSignature> signature = MomentSignature::Create(options.signature);
  if (!signature.ok()) return signature.status();
  return std::unique_ptr<PoseTable>(
      std::make_unique<LinearPoseTable>(options, std::move(signature).value()));
}

double RangeFromScale(double reference_range_m, double scale) {
  return scale > 0 ? reference_range_m * std::sqrt(scale) : 0;
}

double InPlaneRotationRad(double tilt_rad, double theta_rad) {
  double d = std::remainder(tilt_rad - theta_rad, std::numbers::pi);  // [-pi/2, pi/2]
  if (d <= -std::numbers::pi / 2) d += std::numbers::pi;
  return d;
}

}  // namespace uavtb::perception
