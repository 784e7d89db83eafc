// "color_blob" pipeline: colour-blob detector followed by the leader tracker.
#include "uavtb/perception/pipeline/pipeline.h"

namespace uavtb::perception {
namespace {

class ColorBlobPipeline final : public LeaderPipeline {
 public:
  explicit ColorBlobPipeline(const ColorBlobPipelineOptions& options)
      : detector_(CreateColorBlobDetector(options.detector)), tracker_(options.tracker) {}

  LeaderEstimate Process(const PipelineInput& input) override {
    // A dropped or blacked-out frame simply has no detections: the tracker
    // predicts, coasts and eventually declares the leader lost.
    const render::Frame& frame = *input.frames.front();
    detections_ = detector_->Detect(frame);
    return tracker_.Update(detections_, frame.camera_model, input.navigation, frame.stamp);
  }

  const Detections& last_detections() const override { return detections_; }

 private:
  std::unique_ptr<Detector> detector_;
  LeaderTracker tracker_;
  Detections detections_;
};

}  // namespace

Status ColorBlobPipelineOptions::Validate() const {
  if (Status s = detector.Validate(); !s.ok()) return s;
  return tracker.Validate();
}

std::unique_ptr<LeaderPipeline> CreateColorBlobPipeline(const ColorBlobPipelineOptions& options) {
  return std::make_unique<ColorBlobPipeline>(options);
}

}  // namespace uavtb::perception
