// The leader_moments pipeline of a camera with its pose and identification
// tables: loaded from a table file, or rendered from the target's airframe
// at the table grid's poses (shared by the cameras of one run).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// Silhouettes of a leader airframe at the poses of a table grid, and the
// tables built from them.
struct LeaderViews {
  std::vector<perception::PoseAngles> poses;
  std::vector<cv::Mat> masks;    // CV_8UC1, 255 on the leader, cropped to it
  std::vector<double> areas_px;  // coverage-weighted areas (CutLeaderSilhouette)
};
struct LeaderTables {
  std::map<std::string, LeaderViews> views;
  std::map<std::string, std::shared_ptr<const perception::PoseTable>> tables;
};

// Camera `c`'s leader_moments pipeline (c.perception->pipeline ==
// "leader_moments"), on the DM642 kernels for `arithmetic: dm642`, timed by
// the DM642 model for `latency: dm642_model`.
StatusOr<std::unique_ptr<perception::LeaderPipeline>> MakeLeaderMomentsPipeline(
    const Scenario& s, const CameraConfig& c, LeaderTables& cache);

}  // namespace uavtb::scenarios
