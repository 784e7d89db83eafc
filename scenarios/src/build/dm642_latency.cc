#include "dm642_latency.h"

#include <algorithm>

#include "uavtb/perception/moments/zernike.h"
#include "uavtb/perception/pose/pose_table.h"

namespace uavtb::scenarios {

StatusOr<perception::Dm642FrameModel> MakeDm642Latency(const LeaderMomentsConfig& config) {
  perception::Dm642FrameModel d;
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

}  // namespace uavtb::scenarios
