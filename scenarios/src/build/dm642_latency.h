// `latency: dm642_model` (docs/dm642.md, "In the loop"): the DM642 timing
// model of a camera's leader_moments block, for the pipeline's latency
// model (perception/dm642/timed_pipeline.h).
#pragma once

#include "uavtb/core/status.h"
#include "uavtb/perception/dm642/timed_pipeline.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// The model of a camera's leader_moments block (its dm642_model keys; the
// look-up's size from its table: 1331 or 343 entries of 36 Zernike
// magnitudes for the built Database-1 / -2). Errors: options the timing
// model rejects, a table file that does not load.
StatusOr<perception::Dm642FrameModel> MakeDm642Latency(const LeaderMomentsConfig& config);

}  // namespace uavtb::scenarios
