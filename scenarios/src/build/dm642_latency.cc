#include "dm642_latency.h"

#include <algorithm>

#include "uavtb/perception/moments/zernike.h"
#include "uavtb/perception/pose/pose_table.h"

namespace uavtb::scenarios {

StatusOr<Dm642Latency> MakeDm642Latency(const LeaderMomentsConfig& config) {
  Dm642Latency d;
  d.options.cpu_clock_hz = config.dm642_model.cpu_clock_mhz * 1e6;
  d.options.emif_efficiency = config.dm642_model.emif_efficiency;
  d.extra_ms = config.dm642_model.extra_ms;
  d.histogram_bins = config.options.mean_shift.bins;
  if (Status s = d.options.Validate(); !s.ok()) return s;
  if (config.pose == "none") return d;
  if (!config.db_file.empty()) {
    auto table = perception::LoadPoseTable(config.db_file);
    if (!table.ok()) return table.status();
    for (const perception::PoseEntry& e : table.value()->entries()) {
      d.pose_entries += e.object_index == config.options.leader_object;
    }
    d.vector_length = static_cast<int64_t>(table.value()->signature().size());
    return d;
  }
  const perception::PoseGrid grid =
      config.db_grid == 1 ? perception::kDatabase1Grid : perception::kDatabase2Grid;
  d.pose_entries = static_cast<int64_t>(grid.count) * grid.count * grid.count;
  d.vector_length = static_cast<int64_t>(
      perception::ZernikeIndices(perception::PoseTableOptions{}.signature.vector.zernike.max_order)
          .size());
  return d;
}

double ModelledFrameMs(const Dm642Latency& model, const perception::LeaderWork& work) {
  namespace dm642 = perception::dm642;
  const dm642::Options& o = model.options;
  const dm642::LeaderFrame defaults;
  const int64_t w = std::max(work.frame.width, 1), h = std::max(work.frame.height, 1);
  double cycles = dm642::ApproxMedianTime(w, h, o).cycles() +
                  dm642::PackMaskTime(w, h, o).cycles() +
                  2 * dm642::Morphology3x3Time(w, h, o).cycles() +
                  dm642::ComponentsTime(w, h, defaults.mask_runs, o).cycles();
  if (work.blob) {
    const cv::Rect& b = work.blob_box;
    cycles += dm642::UnpackMaskTime(w, b.height, o).cycles() +
              dm642::MomentsTime(b.width, b.height, work.blob_runs, work.blob_pixels, o).cycles() +
              dm642::ZernikeTime(b.width, b.height, work.blob_runs, work.blob_pixels, o).cycles();
    if (model.pose_entries > 0) {
      cycles += dm642::PoseLookupTime(model.pose_entries, model.vector_length, o).cycles();
    }
  }
  if (!work.mean_shift_box.empty()) {
    cycles += dm642::MeanShiftTime(work.mean_shift_box.width, work.mean_shift_box.height,
                                   std::max(work.mean_shift_iterations, 1), model.histogram_bins, o)
                  .cycles();
  }
  return cycles / o.cpu_clock_hz * 1e3 + model.extra_ms;
}

}  // namespace uavtb::scenarios
