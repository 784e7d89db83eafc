#include "uavtb/perception/dm642/timed_pipeline.h"

#include <algorithm>

namespace uavtb::perception {
namespace {

class Dm642TimedPipeline final : public LeaderPipeline, public LatencyModel {
 public:
  Dm642TimedPipeline(std::unique_ptr<LeaderMomentsPipeline> pipeline, const Dm642FrameModel& model)
      : pipeline_(std::move(pipeline)), model_(model) {}

  LeaderEstimate Process(const PipelineInput& input) override {
    LeaderEstimate e = pipeline_->Process(input);
    last_ms_ = ModelledFrameMs(model_, pipeline_->last_work());
    return e;
  }
  const Detections& last_detections() const override { return pipeline_->last_detections(); }
  const LatencyModel* latency_model() const override { return this; }

  const char* name() const override { return "dm642_model"; }
  double LastFrameMs() const override { return last_ms_; }
  bool drops_when_busy() const override { return true; }

 private:
  std::unique_ptr<LeaderMomentsPipeline> pipeline_;
  Dm642FrameModel model_;
  double last_ms_ = 0;
};

}  // namespace

double ModelledFrameMs(const Dm642FrameModel& model, const LeaderWork& work) {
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

std::unique_ptr<LeaderPipeline> CreateDm642TimedPipeline(
    std::unique_ptr<LeaderMomentsPipeline> pipeline, const Dm642FrameModel& model) {
  return std::make_unique<Dm642TimedPipeline>(std::move(pipeline), model);
}

}  // namespace uavtb::perception
