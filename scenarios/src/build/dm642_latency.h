// `latency: dm642_model` (docs/dm642.md, "In the loop"): the DM642 timing
// model's time for each frame the leader_moments pipeline processed, from
// what that frame held (perception::LeaderWork).
#pragma once

#include <cstdint>

#include "uavtb/core/status.h"
#include "uavtb/perception/dm642/timing_model.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

struct Dm642Latency {
  perception::dm642::Options options;
  double extra_ms = 0;          // per frame, for work the model leaves out
  int64_t pose_entries = 0;     // entries searched per look-up (0: no look-up)
  int64_t vector_length = 0;    // moments per entry
  int64_t histogram_bins = 16;  // mean shift
};

// The kernels this frame ran, in the model's pipeline (timing_model.h,
// PredictLeaderFrame): the whole-frame ones always (approximated median,
// pack, opening, components over `mask_runs` runs, assumed 400 as there);
// unpack, moments, Zernike and the look-up of the blob's box when there
// was a blob; the mean-shift step when one ran; plus extra_ms.
// The model of a camera's leader_moments block (its dm642_model keys; the
// look-up's size from its table: 1331 or 343 entries of 36 Zernike
// magnitudes for the built Database-1 / -2). Errors: options the timing
// model rejects, a table file that does not load.
StatusOr<Dm642Latency> MakeDm642Latency(const LeaderMomentsConfig& config);

double ModelledFrameMs(const Dm642Latency& model, const perception::LeaderWork& work);

}  // namespace uavtb::scenarios
