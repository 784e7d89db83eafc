// "color_blob" pipeline: the colour-blob detector, or the figure-ground one
// where colour fails, followed by the leader tracker (pipeline.h).
#include <cmath>
#include <optional>

#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/perception/segment/noise.h"
#include "uavtb/perception/track/camera_pose.h"

namespace uavtb::perception {
namespace {

class ColorBlobPipeline final : public LeaderPipeline {
 public:
  explicit ColorBlobPipeline(const ColorBlobPipelineOptions& options)
      : opt_(options),
        detector_(CreateColorBlobDetector(options.detector)),
        figure_ground_(options.figure_ground, options.adapt),
        tracker_(options.tracker) {}

  LeaderEstimate Process(const PipelineInput& input) override {
    // A dropped or blacked-out frame simply has no detections: the tracker
    // predicts, coasts and eventually declares the leader lost.
    const render::Frame& frame = *input.frames.front();
    const bool colour = frame.valid && frame.image.type() == CV_8UC3;
    const double sigma = colour ? noise_.Update(EstimateNoiseSigma(frame.image, kFrontEndNoiseRowStep)) : noise_.level();
    const bool noisy = opt_.adapt.SmoothingPx(sigma) > 0;
    const std::optional<DetectionPrior> prior =
        opt_.adapt.enabled ? Prior(frame, input.navigation, input.expected_target_world) : std::nullopt;
    detections_.clear();
    bool from_figure_ground = false;
    if (!opt_.adapt.enabled || (!prior && !noisy)) {
      detections_ = detector_->Detect(frame);  // no prior yet: the colour box alone
    } else if (prior && colour) {
      // Noisy: the figure-ground detector alone. Clean: the colour box's
      // detection near the prior, unless the figure-ground one there is
      // wider by more than partial_width (part of the livery hidden or its
      // colour washed out: occlusion, blur), or there is none.
      Detections silhouette = figure_ground_.Detect(frame, *prior, sigma);
      std::optional<Detection> colour_box;
      if (!noisy) colour_box = Nearest(detector_->Detect(frame), *prior);
      if (colour_box && (silhouette.empty() ||
                         colour_box->box.width >= opt_.partial_width * silhouette.front().box.width)) {
        detections_ = {*colour_box};
      } else {
        detections_ = std::move(silhouette);
        from_figure_ground = true;
      }
    }
    if (from_figure_ground && !tracker_.tracking()) Confirm();
    return tracker_.Update(detections_, frame.camera_model, input.navigation, frame.stamp);
  }

  const Detections& last_detections() const override { return detections_; }

 private:
  // Where the leader should be in this frame and how wide: the track's
  // prediction, else the controller's expected target.
  std::optional<DetectionPrior> Prior(const render::Frame& frame, const VehicleState& nav,
                                      const std::optional<Vec3>& expected) const {
    std::optional<Vec3> p_world = tracker_.PredictedPosition(frame.stamp);
    if (!p_world) p_world = expected;
    if (!p_world) return std::nullopt;
    const render::CameraModel& cam = frame.camera_model;
    const Vec3 p_cam = CameraPoseOf(cam, nav).ToCamera(*p_world);
    if (p_cam.z() <= 1.0) return std::nullopt;
    const std::optional<Vec2> uv = cam.Project(p_cam);
    if (!uv) return std::nullopt;
    return DetectionPrior{*uv, cam.fx() * opt_.tracker.leader_span_m / p_cam.z()};
  }

  // The detection nearest the prior within the window the figure-ground
  // detector searches around it.
  std::optional<Detection> Nearest(const Detections& detections, const DetectionPrior& prior) const {
    const double w = std::max(3.0, prior.width_px);
    const double half_x = 0.5 * std::max<double>(opt_.figure_ground.window_min_px,
                                                 opt_.figure_ground.window_widths_x * w);
    const double half_y = 0.5 * std::max<double>(0.75 * opt_.figure_ground.window_min_px,
                                                 opt_.figure_ground.window_widths_y * w);
    std::optional<Detection> best;
    for (const Detection& d : detections) {
      const Vec2 off = d.centroid_px - prior.uv;
      if (std::abs(off.x()) > half_x || std::abs(off.y()) > half_y) continue;
      if (!best || off.squaredNorm() < (best->centroid_px - prior.uv).squaredNorm()) best = d;
    }
    return best;
  }

  // A new track from figure-ground detections: the nearest one must have
  // been seen near the same point in the frames before (within half its
  // width, at least 3 px); until then nothing reaches the tracker.
  void Confirm() {
    if (detections_.empty()) {
      hits_ = 0;
      return;
    }
    const Detection best = detections_.front();
    const double radius = std::max(3.0, 0.5 * best.box.width);
    hits_ = hits_ > 0 && (best.centroid_px - candidate_).norm() <= radius ? hits_ + 1 : 1;
    candidate_ = best.centroid_px;
    detections_.clear();
    if (hits_ >= opt_.confirm_frames) detections_.push_back(best);
  }

  ColorBlobPipelineOptions opt_;
  std::unique_ptr<Detector> detector_;
  FigureGroundDetector figure_ground_;
  LeaderTracker tracker_;
  NoiseTracker noise_;
  Detections detections_;
  Vec2 candidate_ = Vec2::Zero();
  int hits_ = 0;
};

}  // namespace

Status ColorBlobPipelineOptions::Validate() const {
  if (Status s = detector.Validate(); !s.ok()) return s;
  if (Status s = figure_ground.Validate(); !s.ok()) return s;
  if (Status s = adapt.Validate(); !s.ok()) return s;
  if (!(partial_width >= 0 && partial_width <= 1)) {
    return Status::Error("color_blob: partial_width must be in [0, 1], got " + FormatNumber(partial_width));
  }
  if (confirm_frames < 1 || confirm_frames > 30) {
    return Status::Error("color_blob: confirm_frames must be in [1, 30], got " +
                         std::to_string(confirm_frames));
  }
  return tracker.Validate();
}

std::unique_ptr<LeaderPipeline> CreateColorBlobPipeline(const ColorBlobPipelineOptions& options) {
  return std::make_unique<ColorBlobPipeline>(options);
}

}  // namespace uavtb::perception
