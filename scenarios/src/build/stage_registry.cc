#include "build/stage_registry.h"

#include "run/camera_stages.h"
#include "run/control_stages.h"
#include "run/landing_stages.h"
#include "uavtb/perception/pipeline/pipeline.h"

namespace uavtb::scenarios {
namespace {

// The metrics accumulators of the followers whose controller uses `camera`.
std::vector<MetricsAccumulator*> FollowersOf(RunState& run, const CameraConfig& camera) {
  std::vector<MetricsAccumulator*> out;
  for (size_t k = 0; k < run.controllers.size(); ++k) {
    const ControllerConfig& c = *run.controllers[k].config;
    if (c.vehicle == camera.vehicle && c.camera == camera.name) out.push_back(&run.metrics[k]);
  }
  return out;
}

// A leader pipeline's stage and the camera's metrics observer.
Status AddLeaderPipeline(BuildContext& ctx, const CameraConfig& camera, CameraStats& stats,
                         std::unique_ptr<perception::LeaderPipeline> pipeline,
                         std::vector<std::unique_ptr<Stage>>& out) {
  out.push_back(
      std::make_unique<LeaderPipelineStage>(stats, ctx.run.world->timestep(), std::move(pipeline)));
  out.push_back(std::make_unique<CameraObserverStage>(stats, FollowersOf(ctx.run, camera)));
  return Status::Ok();
}

Status MakeColorBlob(BuildContext& ctx, const CameraConfig& camera, CameraStats& stats,
                     std::vector<std::unique_ptr<Stage>>& out) {
  return AddLeaderPipeline(ctx, camera, stats,
                           perception::CreateColorBlobPipeline(camera.perception->color_blob), out);
}

Status MakeLeaderMoments(BuildContext& ctx, const CameraConfig& camera, CameraStats& stats,
                         std::vector<std::unique_ptr<Stage>>& out) {
  auto pipeline = MakeLeaderMomentsPipeline(ctx.scenario, camera, ctx.tables);
  if (!pipeline.ok()) return pipeline.status();
  return AddLeaderPipeline(ctx, camera, stats, std::move(pipeline).value(), out);
}

Status MakeLandingSpot(BuildContext&, const CameraConfig& camera, CameraStats& stats,
                       std::vector<std::unique_ptr<Stage>>& out) {
  out.push_back(std::make_unique<LandingPipelineStage>(stats, camera.perception->landing_spot));
  return Status::Ok();
}

// The landing controller and its observer.
Status MakeLanding(BuildContext& ctx, int k, std::vector<std::unique_ptr<Stage>>& out) {
  RunState& run = ctx.run;
  const ControllerConfig& c = *run.controllers[k].config;
  const Tick period = run.controllers[k].period;
  out.push_back(std::make_unique<LandingControlStage>(c, period));
  out.push_back(
      std::make_unique<LandingObserverStage>(ctx.scenario, *run.world, c, period, run.landing[k]));
  return Status::Ok();
}

// The formation controller, with the leader's radio link before it (source
// radio or both) and the camera's gimbal after it, then its observer.
Status MakeFormation(BuildContext& ctx, int k, std::vector<std::unique_ptr<Stage>>& out) {
  RunState& run = ctx.run;
  const ControllerConfig& c = *run.controllers[k].config;
  const Tick step = run.world->timestep();
  if (c.radio) {
    const RoundedPeriod rp = RoundPeriod(c.radio->rate_hz, step);
    out.push_back(std::make_unique<RadioLinkStage>(
        ctx.scenario, c, rp.period, RoundLatency(c.radio->latency_ms, step), ctx.seed));
  }
  const Tick period = run.controllers[k].period;
  out.push_back(std::make_unique<FormationStage>(c, period));
  if (c.gimbal) {
    for (const CameraConfig& cam : ctx.scenario.cameras) {
      if (cam.vehicle == c.vehicle && cam.name == c.camera) {
        out.push_back(std::make_unique<GimbalStage>(*run.world, cam, *c.gimbal, period));
      }
    }
  }
  out.push_back(std::make_unique<FormationObserverStage>(c, period, run.end, run.metrics[k]));
  return Status::Ok();
}

// The registry: one line per kind.
const std::vector<PipelineKind> kPipelines = {
    {"color_blob", &MakeColorBlob},
    {"leader_moments", &MakeLeaderMoments},
    {"landing_spot", &MakeLandingSpot},
};
const std::vector<ControllerKind> kControllers = {
    {"formation", &MakeFormation},
    {"landing", &MakeLanding},
};

}  // namespace

const std::vector<PipelineKind>& PipelineKinds() { return kPipelines; }
const std::vector<ControllerKind>& ControllerKinds() { return kControllers; }

const PipelineKind* FindPipelineKind(std::string_view name) {
  for (const auto& k : kPipelines) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

const ControllerKind* FindControllerKind(std::string_view name) {
  for (const auto& k : kControllers) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

yaml_reader::Keys PipelineNames() {
  yaml_reader::Keys out;
  for (const auto& k : kPipelines) out.push_back(k.name);
  return out;
}

yaml_reader::Keys ControllerNames() {
  yaml_reader::Keys out;
  for (const auto& k : kControllers) out.push_back(k.name);
  return out;
}

}  // namespace uavtb::scenarios
