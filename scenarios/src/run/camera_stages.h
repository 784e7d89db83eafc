// The stages of a camera: its rig (render, injectors, blackout), its
// perception pipeline, and the observers that measure, capture and film it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "build/builder.h"
#include "output/video.h"
#include "run/messages.h"
#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/subframes.h"
#include "uavtb/render/renderer.h"
#include "uavtb/scenarios/run/stage.h"
#include "uavtb/scenarios/runner.h"

namespace uavtb::scenarios {

// The vehicle a camera is on, from its full name "<vehicle>/<camera>".
std::string VehicleOf(const std::string& camera);

// Renders the camera at its rate, applies its injector chain and any
// camera_blackout, and writes the frame (<camera>/frame) and what the
// simulator knows of it (<camera>/truth, for observers only). Appends what
// the injectors drew to `injection_log` (injections.jsonl) when set.
class CameraRigStage final : public Stage {
 public:
  CameraRigStage(const Scenario& s, sim::World& world, render::Renderer& renderer,
                 CameraStats& stats, std::unique_ptr<render::InjectorChain> injectors,
                 std::unique_ptr<render::WorldSubframeSource> subframes,
                 std::string* injection_log);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  const Scenario& s_;
  sim::World& world_;
  render::Renderer& renderer_;
  CameraStats& stats_;
  std::unique_ptr<render::InjectorChain> injectors_;
  std::unique_ptr<render::WorldSubframeSource> subframes_;
  std::string* injection_log_;
  Channel<render::Frame>* frame_ = nullptr;
  Channel<FrameTruth>* truth_ = nullptr;
};

// A leader pipeline on one camera: reads <camera>/frame, the vehicle's
// <vehicle>/nav and the controller's <camera>/prior; writes
// <camera>/estimate, visible after the pipeline's latency (fixed, or its
// own LatencyModel's per frame; a model that drops frames while busy
// skips them), and <camera>/detections for overlays.
class LeaderPipelineStage final : public Stage {
 public:
  LeaderPipelineStage(CameraStats& stats, Tick step,
                      std::unique_ptr<perception::LeaderPipeline> pipeline);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  CameraStats& stats_;
  Tick step_;
  std::unique_ptr<perception::LeaderPipeline> pipeline_;
  Channel<render::Frame>* frame_ = nullptr;
  Channel<VehicleState>* nav_ = nullptr;
  Channel<perception::TargetPrior>* prior_ = nullptr;
  Channel<perception::LeaderEstimate>* estimate_ = nullptr;
  Channel<perception::Detections>* detections_ = nullptr;
  Tick last_available_ = 0;  // frames reach perception in order, whatever their delay
  Tick busy_until_ = 0;
};

// Metrics of a camera from ground truth: frames in which its target was
// visible, and the range and bearing errors of the estimates made from this
// frame, for each follower whose controller uses the camera.
class CameraObserverStage final : public Stage {
 public:
  CameraObserverStage(CameraStats& stats, std::vector<MetricsAccumulator*> followers);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  CameraStats& stats_;
  std::vector<MetricsAccumulator*> followers_;
  Channel<render::Frame>* frame_ = nullptr;
  Channel<FrameTruth>* truth_ = nullptr;
  Channel<perception::LeaderEstimate>* estimate_ = nullptr;
};

// RunOptions::on_frame for the capture camera (uavtb datagen).
class CaptureStage final : public Stage {
 public:
  CaptureStage(const CameraStats& stats,
               std::function<Status(const CapturedFrame&, bool& stop)> on_frame, bool& stop);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  std::string camera_;
  std::function<Status(const CapturedFrame&, bool& stop)> on_frame_;
  bool& stop_;
  Channel<render::Frame>* frame_ = nullptr;
  Channel<FrameTruth>* truth_ = nullptr;
};

// The camera video with overlays (detections, the estimate of this frame,
// the target's true box).
class VideoStage final : public Stage {
 public:
  VideoStage(const CameraStats& stats, VideoRecorder& video);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  const CameraStats& stats_;
  VideoRecorder& video_;
  Channel<render::Frame>* frame_ = nullptr;
  Channel<FrameTruth>* truth_ = nullptr;
  Channel<perception::LeaderEstimate>* estimate_ = nullptr;
  Channel<perception::Detections>* detections_ = nullptr;
  Channel<perception::LandingSpotEstimate>* landing_ = nullptr;  // a landing_spot camera
};

}  // namespace uavtb::scenarios
