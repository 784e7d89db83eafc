// Options validation and names of the leader_moments pipeline.
#include <cmath>
#include <string>
#include <tuple>
#include <utility>

#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

namespace uavtb::perception {
namespace {

constexpr const char* kName = "leader_moments";

Status InRange(const char* field, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return Status::Ok();
  return Status::Error(std::string(kName) + ": " + field + " must be in [" + FormatNumber(lo) +
                       ", " + FormatNumber(hi) + "], got " + FormatNumber(value));
}

Status AtLeast(const char* field, double value, double lo) {
  if (value >= lo && std::isfinite(value)) return Status::Ok();
  return Status::Error(std::string(kName) + ": " + field + " must be >= " + FormatNumber(lo) +
                       ", got " + FormatNumber(value));
}

}  // namespace

const char* BgsubMethodName(BgsubMethod method) {
  switch (method) {
    case BgsubMethod::kFrameDifference:
      return "frame_difference";
    case BgsubMethod::kApproxMedian:
      return "approx_median";
    case BgsubMethod::kMixtureOfGaussians:
      return "mog";
  }
  return "unknown";
}

const char* LeaderStageName(LeaderStage stage) {
  switch (stage) {
    case LeaderStage::kGrey:
      return "grey";
    case LeaderStage::kNoise:
      return "noise";
    case LeaderStage::kStabilize:
      return "stabilize";
    case LeaderStage::kBgsub:
      return "bgsub";
    case LeaderStage::kBlob:
      return "blob";
    case LeaderStage::kIdentify:
      return "identify";
    case LeaderStage::kTrack:
      return "track";
    case LeaderStage::kPose:
      return "pose";
    case LeaderStage::kFilter:
      return "filter";
  }
  return "unknown";
}

Status LeaderMomentsOptions::Validate() const {
  for (const Status& s :
       {stabilizer.Validate(), frame_difference.Validate(), approx_median.Validate(),
        mixture.Validate(), mean_shift.Validate(), tracker.Validate(), adapt.Validate()}) {
    if (!s.ok()) return s;
  }
  if (Status s = InRange("threshold", threshold, 0, 254); !s.ok()) return s;
  if (close_kernel_px != 0 &&
      (close_kernel_px < 3 || close_kernel_px > 15 || close_kernel_px % 2 == 0)) {
    return Status::Error(std::string(kName) +
                         ": close_kernel_px must be 0 (off) or odd in [3, 15], got " +
                         std::to_string(close_kernel_px));
  }
  for (const auto& [field, value, lo, hi] :
       {std::tuple{"min_area_px", static_cast<double>(min_area_px), 1.0, 1e6},
        {"merge_gap_px", static_cast<double>(merge_gap_px), 0.0, 100.0},
        {"window_growth", window_growth, 0.0, 5.0},
        {"window_pad_px", static_cast<double>(window_pad_px), 0.0, 100.0},
        {"identify_every_n_frames", static_cast<double>(identify_every_n_frames), 1.0, 1000.0},
        {"max_missed_frames", static_cast<double>(max_missed_frames), 0.0, 1000.0}}) {
    if (Status s = InRange(field, value, lo, hi); !s.ok()) return s;
  }
  if (Status s = AtLeast("search_margin_m", search_margin_m, 0); !s.ok()) return s;
  if (Status s = AtLeast("table_fx_px", table_fx_px, 0); !s.ok()) return s;
  if (Status s = AtLeast("leader_object", leader_object, 0); !s.ok()) return s;
  for (const auto& [field, value] : {std::pair{"max_identify_distance", max_identify_distance},
                                     std::pair{"max_pose_distance", max_pose_distance}}) {
    if (!(value > 0 && std::isfinite(value))) {
      return Status::Error(std::string(kName) + ": " + field + " must be > 0, got " +
                           FormatNumber(value));
    }
  }
  return Status::Ok();
}

}  // namespace uavtb::perception
