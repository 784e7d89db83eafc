#include "builder.h"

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
  spec.wind = s.wind;
  spec.environment = s.environment;
  spec.msaa_samples = s.msaa_samples;
  return spec;
}

int LabelIdOf(const sim::World& world, const std::string& name) {
  for (const auto& o : world.objects()) {
    if (o.name == name) return o.label_id;
  }
  return 0;
}

}  // namespace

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
  run->scheduler = std::make_unique<Scheduler>(step);

  for (const auto& v : s.vehicles) {
    VehicleRuntime rt;
    const int index = w.VehicleIndex(v.name);
    rt.autopilot = std::make_unique<sim::Autopilot>(w.vehicle_spec(index).params, v.autopilot);
    if (!v.path.empty()) {
      rt.autopilot->SetPath(v.path);
    } else {
      rt.autopilot->SetPositionSetpoint(v.start_pos, DegToRad(v.start_yaw_deg));
    }
    run->vehicles.push_back(std::move(rt));
  }

  LeaderTables tables;
  for (const auto& c : s.cameras) {
    CameraStage cam;
    cam.config = &c;
    cam.full_name = c.vehicle + "/" + c.name;
    cam.vehicle = w.VehicleIndex(c.vehicle);
    const RoundedPeriod p = RoundPeriod(c.rate_hz, step);
    if (p.actual_hz != p.requested_hz) {
      run->notes.push_back("camera " + cam.full_name + ": rate " + std::to_string(p.requested_hz) +
                           " Hz rounded to " + std::to_string(p.actual_hz) + " Hz");
    }
    cam.schedule_id = run->scheduler->Add("camera " + cam.full_name, p.period);
    auto model = run->renderer->Model(w, cam.full_name);
    if (!model.ok()) return model.status();
    cam.model = model.value();
    cam.request.depth = c.depth;
    cam.request.segmentation = c.segmentation;
    cam.request.ir = c.ir;
    cam.request.labels = true;
    if (!c.injectors.empty()) {
      std::vector<std::unique_ptr<render::Injector>> members;
      for (const auto& inj : c.injectors) members.push_back(MakeInjector(inj));
      // Member i draws from Rng(seed, "inject.<name>", "<vehicle>/<camera>").
      cam.injectors =
          std::make_unique<render::InjectorChain>(std::move(members), seed, cam.full_name);
      const render::InjectorNeeds needs = cam.injectors->needs();
      cam.request.segmentation |= needs.segmentation;
      if (needs.subframes) {
        cam.subframes = std::make_unique<render::WorldSubframeSource>(w, *run->renderer,
                                                                      cam.full_name, cam.request);
      }
    }
    if (c.perception) {
      auto pipeline = MakePipeline(s, c, tables);
      if (!pipeline.ok()) return pipeline.status();
      cam.pipeline = std::move(pipeline).value();
      cam.moments = dynamic_cast<perception::LeaderMomentsPipeline*>(cam.pipeline.get());
      cam.latency = RoundLatency(c.perception->latency_ms, step);
      if (c.perception->pipeline == "leader_moments" &&
          c.perception->leader_moments.latency == "dm642_model") {
        auto model = MakeDm642Latency(c.perception->leader_moments);
        if (!model.ok()) return model.status();
        cam.dm642 = std::move(model).value();
      }
      cam.target_label_id = LabelIdOf(w, c.perception->target);
    }
    run->cameras.push_back(std::move(cam));
  }

  for (const auto& c : s.controllers) {
    ControllerStage ctl;
    ctl.config = &c;
    ctl.vehicle = w.VehicleIndex(c.vehicle);
    ctl.leader_vehicle = w.VehicleIndex(c.leader);
    for (size_t i = 0; i < run->cameras.size(); ++i) {
      const auto& cam = run->cameras[i];
      if (cam.config->vehicle == c.vehicle && cam.config->name == c.camera) {
        ctl.camera_stage = static_cast<int>(i);
      }
    }
    if (c.radio) {
      // Each link draws from Rng(seed, "radio", "<leader>/<follower>").
      ctl.radio.emplace(*c.radio, seed, c.leader + "/" + c.vehicle);
      const RoundedPeriod rp = RoundPeriod(c.radio->rate_hz, step);
      ctl.radio_schedule_id = run->scheduler->Add("radio " + c.leader + "/" + c.vehicle, rp.period);
      ctl.radio_latency = RoundLatency(c.radio->latency_ms, step);
    }
    const RoundedPeriod p = RoundPeriod(c.rate_hz, step);
    if (p.actual_hz != p.requested_hz) {
      run->notes.push_back("controller " + c.vehicle + ": rate " + std::to_string(p.requested_hz) +
                           " Hz rounded to " + std::to_string(p.actual_hz) + " Hz");
    }
    ctl.schedule_id = run->scheduler->Add("controller " + c.vehicle, p.period);
    run->vehicles[ctl.vehicle].controlled = true;
    run->controllers.push_back(std::move(ctl));
  }
  return run;
}

void ApplyEvents(const Scenario& s, Tick now, RunState& run) {
  // An event at time t fires on the first tick at or after t.
  const Tick step = run.world->timestep();
  auto fires = [&](double t_s) {
    const Tick t = FromSeconds(t_s);
    return t <= now && t > now - step;
  };
  for (const auto& e : s.events) {
    switch (e.type) {
      case EventConfig::Type::kPathChange:
        if (fires(e.at_s)) {
          run.vehicles[run.world->VehicleIndex(e.vehicle)].autopilot->SetPath(e.path);
        }
        break;
      case EventConfig::Type::kLeaderLoss: {
        // Level, not edge: hidden while any leader_loss of this vehicle
        // covers `now`, so overlapping events do not un-hide it early.
        bool hidden = false;
        for (const auto& other : s.events) {
          hidden |= other.type == EventConfig::Type::kLeaderLoss && other.vehicle == e.vehicle &&
                    now >= FromSeconds(other.from_s) && now < FromSeconds(other.to_s);
        }
        run.world->SetVisible(LabelIdOf(*run.world, e.vehicle), !hidden);
        break;
      }
      case EventConfig::Type::kCameraBlackout:
      case EventConfig::Type::kRadioLoss:
        break;  // applied per frame or message, see CameraBlackedOut and RadioLost
    }
  }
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
