// A leader perception pipeline: the frames of its camera(s), the vehicle's
// own navigation estimate and the expected target in; a LeaderEstimate out.
// The run stamps the estimate `available` after the pipeline's compute
// latency: the scenario's fixed latency_ms, or the pipeline's own
// LatencyModel where it has one (the DM642 timing model,
// dm642/timed_pipeline.h).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/detect/detector.h"
#include "uavtb/perception/detect/figure_ground.h"
#include "uavtb/perception/messages.h"
#include "uavtb/perception/segment/noise.h"
#include "uavtb/perception/track/leader_tracker.h"
#include "uavtb/render/frame.h"

namespace uavtb::perception {

// What a pipeline is given per update.
struct PipelineInput {
  // One frame per camera the pipeline reads, in its declared order (one for
  // a monocular pipeline, two for a stereo pair), all of the same stamp.
  std::vector<const render::Frame*> frames;
  // The observing vehicle's own navigation estimate at the frames' stamp
  // (its GNSS/INS solution, not the simulator's state).
  VehicleState navigation;
  // Where the target is expected (world frame): the controller's held
  // estimate, or the formation topology's point without one. A prior, not a
  // measurement; pipelines that search a window around it (leader_moments)
  // use it, others ignore it. Unset before the controller first ran.
  std::optional<Vec3> expected_target_world;
};

// A pipeline's model of its own compute time per frame (the hardware it is
// meant to run on). Without one the scenario's fixed latency_ms applies.
class LatencyModel {
 public:
  virtual ~LatencyModel() = default;
  // Names the model in report.json ("dm642_model": <name>_ms, <name>_capacity_fps).
  virtual const char* name() const = 0;
  // Compute time of the frame the last Process call handled, ms.
  virtual double LastFrameMs() const = 0;
  // True for one processor without a queue: a frame that arrives while the
  // previous one is still being processed is dropped unprocessed.
  virtual bool drops_when_busy() const = 0;
};

class LeaderPipeline {
 public:
  virtual ~LeaderPipeline() = default;
  virtual LeaderEstimate Process(const PipelineInput& input) = 0;
  // Detections of the last Process call (for overlays).
  virtual const Detections& last_detections() const = 0;
  // The pipeline's own compute-time model, or null (the fixed latency).
  virtual const LatencyModel* latency_model() const { return nullptr; }

  // One camera's frame (tests and benches).
  LeaderEstimate ProcessFrame(const render::Frame& frame, const VehicleState& navigation,
                              const std::optional<Vec3>& expected_target_world = std::nullopt) {
    return Process(PipelineInput{{&frame}, navigation, expected_target_world});
  }
};

// "color_blob": ColorBlob detector + LeaderTracker, with a front end that
// adapts to the camera (docs/pipelines.md, color_blob under camera defects):
// the frame's noise sigma (segment/noise.h, followed over frames) and a
// prior, where the leader is expected (the track's prediction, else the
// controller's expected target) and how wide it is there. Without a prior
// a clean frame goes through the colour box alone and a noisy one gives
// nothing. With one, a noisy frame (sigma above
// adapt.noise_floor) goes to the figure-ground detector
// (detect/figure_ground.h) in a window around the prior; a clean one to the
// colour box too, whose detection nearest the prior is taken unless the
// figure-ground blob there is wider than it by more than partial_width
// (part of the livery hidden, or its colour washed out by blur or JPEG). A
// track that starts from figure-ground detections needs confirm_frames
// consecutive ones near the same point (a noise blob seldom lasts two
// frames). adapt.enabled false: the colour box alone, as before.
struct ColorBlobPipelineOptions {
  ColorBlobOptions detector;
  LeaderTrackerOptions tracker;
  // enabled false: the colour box alone, as before adaptation.
  NoiseAdaptOptions adapt;
  FigureGroundOptions figure_ground;
  // A clean frame's colour box narrower than this fraction of the
  // figure-ground blob at the same place is a part of the leader.
  double partial_width = 0.85;
  int confirm_frames = 2;
  Status Validate() const;
};
std::unique_ptr<LeaderPipeline> CreateColorBlobPipeline(const ColorBlobPipelineOptions& options);

}  // namespace uavtb::perception
