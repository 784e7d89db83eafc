// A perception pipeline: Frame in, LeaderEstimate out. The scheduler stamps
// the estimate `available` after the pipeline's declared compute latency.
#pragma once

#include <memory>
#include <string>

#include "uavtb/core/status.h"
#include "uavtb/perception/detect/detector.h"
#include "uavtb/perception/messages.h"
#include "uavtb/perception/track/leader_tracker.h"
#include "uavtb/render/frame.h"

namespace uavtb::perception {

class LeaderPipeline {
 public:
  virtual ~LeaderPipeline() = default;
  // `ego` is the observing vehicle's own state at the frame's stamp.
  virtual LeaderEstimate Process(const render::Frame& frame, const VehicleState& ego) = 0;
  // Detections of the last Process call (for overlays).
  virtual const Detections& last_detections() const = 0;
  // Where the formation topology puts the leader now (world frame): the
  // follower's prescribed offset applied backwards from its own pose. A
  // prior, not a measurement; pipelines that search a window around it
  // (leader_moments, leader_moments_pipeline.h) use it, others ignore it.
  virtual void SetExpectedLeader(const Vec3& /*p_world*/) {}
};

// "color_blob": ColorBlob detector + LeaderTracker.
struct ColorBlobPipelineOptions {
  ColorBlobOptions detector;
  LeaderTrackerOptions tracker;
  Status Validate() const;
};
std::unique_ptr<LeaderPipeline> CreateColorBlobPipeline(const ColorBlobPipelineOptions& options);

}  // namespace uavtb::perception
