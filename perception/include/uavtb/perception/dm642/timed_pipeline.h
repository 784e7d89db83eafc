// The leader_moments pipeline timed as on a DM642 (docs/dm642.md, "In the
// loop"): a LeaderPipeline whose LatencyModel gives, for every frame, the
// DM642 timing model's time for what that frame held (perception::LeaderWork),
// and which, like the board, drops a frame that arrives while it is busy.
#pragma once

#include <cstdint>
#include <memory>

#include "uavtb/perception/dm642/timing_model.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

namespace uavtb::perception {

struct Dm642FrameModel {
  dm642::Options options;
  double extra_ms = 0;          // per frame, for work the model leaves out (the stabiliser)
  int64_t pose_entries = 0;     // entries searched per look-up (0: no look-up)
  int64_t vector_length = 0;    // moments per entry
  int64_t histogram_bins = 16;  // mean shift
};

// The kernels this frame ran, in the model's pipeline (timing_model.h,
// PredictLeaderFrame): the whole-frame ones always (approximated median,
// pack, opening, components over `mask_runs` runs, assumed 400 as there);
// unpack, moments, Zernike and the look-up of the blob's box when there
// was a blob; the mean-shift step when one ran; plus extra_ms.
double ModelledFrameMs(const Dm642FrameModel& model, const LeaderWork& work);

// `pipeline` with the model as its latency model ("dm642_model").
std::unique_ptr<LeaderPipeline> CreateDm642TimedPipeline(
    std::unique_ptr<LeaderMomentsPipeline> pipeline, const Dm642FrameModel& model);

}  // namespace uavtb::perception
