#include "build/builder.h"

#include "build/stage_registry.h"
#include "run/camera_stages.h"
#include "run/record_stage.h"
#include "run/vehicle_stages.h"
#include "uavtb/core/frames.h"
#include "uavtb/scenarios/config/injector_registry.h"

namespace uavtb::scenarios {
namespace {

sim::WorldSpec MakeWorldSpec(const Scenario& s, std::uint64_t seed) {
  sim::WorldSpec spec;
  spec.seed = seed;
  spec.world_file = s.world_file;
  spec.vehicle_template = s.vehicle_template;
  spec.timestep_s = s.physics_dt_s;
  for (const auto& v : s.vehicles) {
    sim::VehicleSpec vs;
    vs.name = v.name;
    vs.type = v.type;
    vs.start_pos = v.start_pos;
    vs.start_yaw_rad = DegToRad(v.start_yaw_deg);
    vs.livery_rgb = v.livery_rgb;
    vs.airframe = v.airframe;
    for (const auto& c : s.cameras) {
      if (c.vehicle == v.name) vs.cameras.push_back(c.mount);
    }
    spec.vehicles.push_back(std::move(vs));
  }
  spec.actors = s.actors;
  spec.layout = s.layout;
  spec.crowd = s.crowd;
  spec.duration_s = s.duration_s;
  spec.wind = s.wind;
  spec.environment = s.environment;
  spec.msaa_samples = s.msaa_samples;
  return spec;
}

// A stage's period from its rate, with a note when the rate was rounded.
Tick PeriodOf(double rate_hz, Tick step, const std::string& what, RunState& run) {
  const RoundedPeriod p = RoundPeriod(rate_hz, step);
  if (p.actual_hz != p.requested_hz) {
    run.notes.push_back(what + ": rate " + std::to_string(p.requested_hz) + " Hz rounded to " +
                        std::to_string(p.actual_hz) + " Hz");
  }
  return p.period;
}

Status AddCamera(BuildContext& ctx, const CameraConfig& c, CameraStats& stats) {
  RunState& run = ctx.run;
  std::unique_ptr<render::InjectorChain> chain;
  std::unique_ptr<render::WorldSubframeSource> subframes;
  if (!c.injectors.empty()) {
    // Member i draws from Rng(seed, "inject.<name>", "<vehicle>/<camera>").
    chain = BuildChain(c.injectors, ctx.seed, stats.full_name);
    const render::InjectorNeeds needs = chain->needs();
    stats.request.segmentation |= needs.segmentation;
    if (needs.subframes) {
      subframes = std::make_unique<render::WorldSubframeSource>(*run.world, *run.renderer,
                                                                stats.full_name, stats.request);
    }
  }
  run.stages.push_back(std::make_unique<CameraRigStage>(ctx.scenario, *run.world, *run.renderer,
                                                        stats, std::move(chain),
                                                        std::move(subframes), &run.injections));
  if (!c.perception) return Status::Ok();
  const PipelineKind* kind = FindPipelineKind(c.perception->pipeline);
  if (kind == nullptr) return Status::Internal("no pipeline kind " + c.perception->pipeline);
  return kind->make(ctx, c, stats, run.stages);
}

}  // namespace

int LabelIdOf(const sim::World& world, const std::string& name) {
  for (const auto& o : world.objects()) {
    if (o.name == name) return o.label_id;
  }
  return 0;
}

StatusOr<std::unique_ptr<RunState>> BuildRun(const Scenario& s, std::uint64_t seed) {
  auto run = std::make_unique<RunState>();
  run->seed = seed;
  auto world = sim::World::Create(MakeWorldSpec(s, seed));
  if (!world.ok()) return world.status();
  run->world = std::move(world).value();
  sim::World& w = *run->world;
  auto renderer = render::Renderer::Create(w);
  if (!renderer.ok()) return renderer.status();
  run->renderer = std::move(renderer).value();
  const Tick step = w.timestep();
  run->end = FromSeconds(s.duration_s);
  run->metrics.assign(s.controllers.size(), MetricsAccumulator(s.metrics_after_s));
  run->landing.assign(s.controllers.size(), LandingMetrics{});
  run->recorder = Recorder(TimeseriesColumns(s));

  // What the report says of each camera and controller; the stages fill it.
  run->cameras.reserve(s.cameras.size());
  for (const auto& c : s.cameras) {
    CameraStats& cam = run->cameras.emplace_back();
    cam.config = &c;
    cam.full_name = c.vehicle + "/" + c.name;
    cam.period = PeriodOf(c.rate_hz, step, "camera " + cam.full_name, *run);
    cam.request.depth = c.depth;
    cam.request.segmentation = c.segmentation;
    cam.request.ir = c.ir;
    cam.request.labels = true;
    if (c.perception) {
      cam.has_pipeline = true;
      cam.fixed_latency = RoundLatency(c.perception->latency_ms, step);
      cam.target_label_id = LabelIdOf(w, c.perception->target);
    }
  }
  for (const auto& c : s.controllers) {
    run->controllers.push_back({&c, PeriodOf(c.rate_hz, step, "controller " + c.vehicle, *run)});
  }

  // The stages, in firing order (docs/design.md, Time).
  LeaderTables tables;
  BuildContext ctx{s, *run, seed, tables};
  std::vector<Stage*> autopilots;
  for (int v = 0; v < w.num_vehicles(); ++v) {
    const VehicleConfig& vc = s.vehicles[v];
    auto nav = std::make_unique<sim::Navigation>(vc.navigation.value_or(s.navigation), seed,
                                                 vc.name, step);
    run->stages.push_back(std::make_unique<NavigationStage>(w, v, vc.name, std::move(nav)));
    run->open_loop.push_back(run->stages.back().get());
  }
  run->stages.push_back(std::make_unique<EventsStage>(s, w));
  run->open_loop.push_back(run->stages.back().get());
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    if (Status st = AddCamera(ctx, s.cameras[i], run->cameras[i]); !st.ok()) return st;
  }
  for (size_t k = 0; k < s.controllers.size(); ++k) {
    const ControllerKind* kind = FindControllerKind(s.controllers[k].type);
    if (kind == nullptr) return Status::Internal("no controller kind " + s.controllers[k].type);
    if (Status st = kind->make(ctx, static_cast<int>(k), run->stages); !st.ok()) return st;
  }
  run->stages.push_back(std::make_unique<RecordStage>(
      s, w, RoundPeriod(s.output.record_rate_hz, step).period, run->metrics, run->recorder));
  for (int v = 0; v < w.num_vehicles(); ++v) {
    const VehicleConfig& vc = s.vehicles[v];
    auto autopilot = std::make_unique<sim::Autopilot>(w.vehicle_spec(v).params, vc.autopilot);
    if (!vc.path.empty()) {
      autopilot->SetPath(vc.path);
    } else {
      autopilot->SetPositionSetpoint(vc.start_pos, DegToRad(vc.start_yaw_deg));
    }
    run->stages.push_back(std::make_unique<AutopilotStage>(w, v, vc.name, std::move(autopilot)));
    run->open_loop.push_back(run->stages.back().get());
  }
  run->stages.push_back(std::make_unique<PhysicsStage>(w));
  run->open_loop.push_back(run->stages.back().get());
  return run;
}

void AddObserver(RunState& run, std::unique_ptr<Stage> stage) {
  auto first_advance = std::find_if(run.stages.begin(), run.stages.end(), [](const auto& st) {
    return st->phase() == Stage::Phase::kAdvance;
  });
  run.stages.insert(first_advance, std::move(stage));
}

Status ConnectStages(RunState& run) {
  Wiring wiring(run.bus);
  for (const auto& stage : run.stages) {
    wiring.Begin(stage->name());
    stage->Connect(wiring);
  }
  return wiring.Check();
}

bool RadioLost(const Scenario& s, const std::string& vehicle, Tick now) {
  for (const auto& e : s.events) {
    if (e.type == EventConfig::Type::kRadioLoss && (e.vehicle.empty() || e.vehicle == vehicle) &&
        now >= FromSeconds(e.from_s) && now < FromSeconds(e.to_s)) {
      return true;
    }
  }
  return false;
}

bool CameraBlackedOut(const Scenario& s, const std::string& camera, Tick now) {
  for (const auto& e : s.events) {
    if (e.type == EventConfig::Type::kCameraBlackout && e.camera == camera &&
        now >= FromSeconds(e.from_s) && now < FromSeconds(e.to_s)) {
      return true;
    }
  }
  return false;
}

}  // namespace uavtb::scenarios
