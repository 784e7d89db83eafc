#include "run/camera_stages.h"

#include <algorithm>
#include <cmath>

#include "uavtb/core/frames.h"
#include "uavtb/scenarios/output/injection_records.h"

namespace uavtb::scenarios {
namespace {

Status Internal(const Status& st) {
  return st.ok() || st.internal() ? st : Status::Internal(st.message());
}

const render::ObjectLabel* FindLabel(const render::GroundTruth& truth, int label_id) {
  for (const auto& l : truth.labels) {
    if (l.label_id == label_id) return &l;
  }
  return nullptr;
}

}  // namespace

std::string VehicleOf(const std::string& camera) { return camera.substr(0, camera.find('/')); }

CameraRigStage::CameraRigStage(const Scenario& s, sim::World& world, render::Renderer& renderer,
                               CameraStats& stats, std::unique_ptr<render::InjectorChain> injectors,
                               std::unique_ptr<render::WorldSubframeSource> subframes,
                               std::string* injection_log)
    : Stage("camera " + stats.full_name, "", stats.period),
      s_(s),
      world_(world),
      renderer_(renderer),
      stats_(stats),
      injectors_(std::move(injectors)),
      subframes_(std::move(subframes)),
      injection_log_(injection_log) {}

void CameraRigStage::Connect(Wiring& wiring) {
  frame_ = wiring.Writes<render::Frame>(stats_.full_name + "/frame");
  truth_ = wiring.Writes<FrameTruth>(stats_.full_name + "/truth");
}

Status CameraRigStage::Step(Tick now, StageTimer& timer) {
  FrameTruth truth;
  truth.stamp = now;
  StatusOr<render::Frame> frame = [&] {
    StageTimer::Scope scope(timer, "render");
    return renderer_.Render(world_, stats_.full_name, stats_.request, &truth.truth);
  }();
  if (!frame.ok()) return Internal(frame.status());
  if (injectors_) {
    StageTimer::Scope scope(timer, "inject");
    if (Status st =
            injectors_->Apply(frame.value(), &truth.truth, &truth.injections, subframes_.get());
        !st.ok()) {
      return st;
    }
    if (injection_log_) *injection_log_ += InjectionLine(now, stats_.full_name, truth.injections);
  }
  // A blackout is the camera delivering black frames: after the injectors.
  truth.blacked_out = CameraBlackedOut(s_, stats_.full_name, now);
  if (truth.blacked_out) frame->image.setTo(cv::Scalar::all(0));
  ++stats_.frames;
  if (!frame->valid) ++stats_.frames_dropped;
  frame_->Publish(now, std::move(frame).value());
  truth_->Publish(now, std::move(truth));
  return Status::Ok();
}

LeaderPipelineStage::LeaderPipelineStage(CameraStats& stats, Tick step,
                                         std::unique_ptr<perception::LeaderPipeline> pipeline)
    : Stage("perception " + stats.full_name, "perception", stats.period),
      stats_(stats),
      step_(step),
      pipeline_(std::move(pipeline)) {
  if (const perception::LatencyModel* m = pipeline_->latency_model())
    stats_.latency_model = m->name();
}

void LeaderPipelineStage::Connect(Wiring& wiring) {
  const std::string& cam = stats_.full_name;
  frame_ = wiring.Reads<render::Frame>(cam + "/frame");
  nav_ = wiring.Reads<VehicleState>(VehicleOf(cam) + "/nav");
  prior_ = wiring.ReadsOptional<perception::TargetPrior>(cam + "/prior");
  estimate_ = wiring.Writes<perception::LeaderEstimate>(cam + "/estimate");
  detections_ = wiring.Writes<perception::Detections>(cam + "/detections");
}

Status LeaderPipelineStage::Step(Tick now, StageTimer& timer) {
  const render::Frame* frame = frame_->Latest(now);
  const VehicleState* nav = nav_->Latest(now);
  if (frame == nullptr || nav == nullptr)
    return Status::Internal(name() + ": no frame or navigation");
  const perception::LatencyModel* model = pipeline_->latency_model();
  // A processor without a queue drops a frame that reaches it while busy,
  // as the board does (no estimate from it).
  if (model && model->drops_when_busy() && now + frame->delay < busy_until_) {
    ++stats_.frames_busy;
    return Status::Ok();
  }
  perception::PipelineInput input;
  input.frames = {frame};
  input.navigation = *nav;
  if (const perception::TargetPrior* prior = prior_->Latest(now)) {
    input.expected_target_world = prior->p_world;
  }
  perception::LeaderEstimate estimate;
  {
    StageTimer::Scope scope(timer, "perception");
    estimate = pipeline_->Process(input);
  }
  estimate.stamp = now;
  Tick latency = stats_.fixed_latency;
  if (model) {
    const double ms = model->LastFrameMs();
    stats_.modelled_ms.push_back(ms);
    latency = std::max<Tick>(step_, RoundLatency(ms, step_));
    if (model->drops_when_busy()) busy_until_ = now + frame->delay + latency;
  }
  // In order: a frame delayed less than its predecessor waits for it.
  estimate.available = std::max(now + frame->delay + latency, last_available_);
  last_available_ = estimate.available;
  if (estimate.has_measurement) ++stats_.frames_with_detection;
  detections_->Publish(now, pipeline_->last_detections());
  estimate_->Publish(now, estimate.available, estimate);
  return Status::Ok();
}

CameraObserverStage::CameraObserverStage(CameraStats& stats,
                                         std::vector<MetricsAccumulator*> followers)
    : Stage("metrics " + stats.full_name, "", stats.period),
      stats_(stats),
      followers_(std::move(followers)) {}

void CameraObserverStage::Connect(Wiring& wiring) {
  frame_ = wiring.Reads<render::Frame>(stats_.full_name + "/frame");
  truth_ = wiring.Reads<FrameTruth>(stats_.full_name + "/truth");
  estimate_ = wiring.ReadsOptional<perception::LeaderEstimate>(stats_.full_name + "/estimate");
}

Status CameraObserverStage::Step(Tick now, StageTimer&) {
  const render::Frame* frame = frame_->Latest(now);
  const FrameTruth* truth = truth_->Latest(now);
  if (frame == nullptr || truth == nullptr) return Status::Ok();
  const render::ObjectLabel* target = FindLabel(truth->truth, stats_.target_label_id);
  if (target && target->in_view && !truth->blacked_out && frame->valid) {
    ++stats_.frames_target_visible;
  }
  // The estimate made from this frame, if the pipeline processed it.
  const perception::LeaderEstimate* e = estimate_->Newest();
  if (e == nullptr || e->stamp != now || !e->has_measurement || !target || !target->in_view) {
    return Status::Ok();
  }
  // Filtered range against the true camera-to-leader distance; the bearing
  // of the measurement against the true direction.
  const double c = e->p_cam.normalized().dot(target->p_cam_obj.normalized());
  const double bearing_err_deg = RadToDeg(std::acos(std::clamp(c, -1.0, 1.0)));
  for (MetricsAccumulator* m : followers_) {
    m->AddRange(e->range_m, target->range_m);
    m->AddBearing(bearing_err_deg);
  }
  return Status::Ok();
}

CaptureStage::CaptureStage(const CameraStats& stats,
                           std::function<Status(const CapturedFrame&, bool& stop)> on_frame,
                           bool& stop)
    : Stage("capture " + stats.full_name, "", stats.period),
      camera_(stats.full_name),
      on_frame_(std::move(on_frame)),
      stop_(stop) {}

void CaptureStage::Connect(Wiring& wiring) {
  frame_ = wiring.Reads<render::Frame>(camera_ + "/frame");
  truth_ = wiring.Reads<FrameTruth>(camera_ + "/truth");
}

Status CaptureStage::Step(Tick now, StageTimer&) {
  const render::Frame* frame = frame_->Latest(now);
  const FrameTruth* truth = truth_->Latest(now);
  if (frame == nullptr || truth == nullptr) return Status::Ok();
  bool stop = false;
  Status st = on_frame_({now, frame, &truth->truth, &truth->injections}, stop);
  if (stop) stop_ = true;
  return st;
}

VideoStage::VideoStage(const CameraStats& stats, VideoRecorder& video)
    : Stage("video " + stats.full_name, "video", stats.period), stats_(stats), video_(video) {}

void VideoStage::Connect(Wiring& wiring) {
  frame_ = wiring.Reads<render::Frame>(stats_.full_name + "/frame");
  truth_ = wiring.Reads<FrameTruth>(stats_.full_name + "/truth");
  estimate_ = wiring.ReadsOptional<perception::LeaderEstimate>(stats_.full_name + "/estimate");
  detections_ = wiring.ReadsOptional<perception::Detections>(stats_.full_name + "/detections");
  landing_ =
      wiring.ReadsOptional<perception::LandingSpotEstimate>(stats_.full_name + "/landing_spot");
}

Status VideoStage::Step(Tick now, StageTimer&) {
  const render::Frame* frame = frame_->Latest(now);
  const FrameTruth* truth = truth_->Latest(now);
  if (frame == nullptr || truth == nullptr) return Status::Ok();
  if (stats_.has_pipeline && !stats_.config->perception->leader()) {
    const perception::LandingSpotEstimate* e = landing_->Newest();
    return Internal(video_.AddLanding(*frame, e && e->stamp == now ? e : nullptr));
  }
  static const perception::Detections kNone;
  const perception::Detections* detections = detections_->Latest(now);
  // The estimate of this frame (none when the pipeline skipped it).
  const perception::LeaderEstimate* e = estimate_->Newest();
  const perception::LeaderEstimate skipped;
  const perception::LeaderEstimate* estimate =
      !stats_.has_pipeline ? nullptr : (e && e->stamp == now ? e : &skipped);
  return Internal(video_.Add(*frame, detections ? *detections : kNone, estimate,
                             FindLabel(truth->truth, stats_.target_label_id)));
}

}  // namespace uavtb::scenarios
