// A datagen sequence's scenario (docs/datagen.md, Randomisation): the spec's
// scenario with what sequence k drew from Rng(seed, "datagen.sequence", k)
// applied, and the record of those draws.
#include <algorithm>

#include "datagen_internal.h"
#include "uavtb/core/frames.h"

namespace uavtb::workflows::datagen_internal {
namespace {

double Draw(Rng& rng, const DrawRange& r) {
  return r.integer ? static_cast<double>(rng.UniformInt(static_cast<std::int64_t>(r.lo),
                                                        static_cast<std::int64_t>(r.hi)))
                   : rng.Uniform(r.lo, r.hi);
}

// flight: path. The capture vehicle's formation controller gives way to a
// path of its own: the leader's waypoints shifted by the formation offset in
// each leg's heading frame, at the leader's speeds, starting in formation.
// Both vehicles fly by their autopilots, so the relative motion is that of a
// well-kept formation whatever the images look like, and the capture
// camera's perception (now unused) is dropped.
void FlyOffsetPath(Scenario& s, size_t controller) {
  const ControllerConfig c = s.controllers[controller];
  s.controllers.erase(s.controllers.begin() + static_cast<std::ptrdiff_t>(controller));
  std::string leader_name;
  for (auto& cam : s.cameras) {
    if (cam.vehicle != c.vehicle || cam.name != c.camera || !cam.perception) continue;
    leader_name = cam.perception->target;
    bool used = false;
    for (const auto& other : s.controllers)
      used |= other.vehicle == c.vehicle && other.camera == c.camera;
    if (!used) cam.perception.reset();
  }
  const VehicleConfig* leader = nullptr;
  for (const auto& v : s.vehicles) {
    if (v.name == leader_name) leader = &v;
  }
  if (!leader) return;
  const Vec3& offset = c.formation.offset_leader_frame;
  const double yaw0 = DegToRad(leader->start_yaw_deg);
  for (auto& v : s.vehicles) {
    if (v.name != c.vehicle) continue;
    v.start_pos = leader->start_pos + RotZ(yaw0) * offset;
    v.start_yaw_deg = leader->start_yaw_deg;
    v.autopilot = leader->autopilot;
    v.path.clear();
    Vec3 from = leader->start_pos;
    double heading = yaw0;
    for (const sim::Waypoint& w : leader->path) {
      const Vec2 leg = (w.p_world - from).head<2>();
      if (leg.norm() > 1e-6) heading = std::atan2(leg.y(), leg.x());
      v.path.push_back({w.p_world + RotZ(heading) * offset, w.speed_mps});
      from = w.p_world;
    }
  }
}

// randomize.environment into the scenario's environment; every value drawn
// is recorded (rounded as used).
void DrawEnvironment(const DatagenRandomization& r, Rng& rng, sim::EnvironmentOptions& env,
                     Json& drawn) {
  Json e = Json::object();
  if (r.time_of_day_h.given) {
    env.time_of_day_h = Round(Draw(rng, r.time_of_day_h), 1e4);
    env.sun_elevation_deg.reset();
    env.sun_azimuth_deg.reset();
    e["time_of_day_h"] = *env.time_of_day_h;
  }
  if (r.sun_elevation_deg.given || r.sun_azimuth_deg.given) {
    env.time_of_day_h.reset();
    if (r.sun_elevation_deg.given) env.sun_elevation_deg = Round(Draw(rng, r.sun_elevation_deg));
    if (!env.sun_elevation_deg) env.sun_elevation_deg = 45;
    if (r.sun_azimuth_deg.given) env.sun_azimuth_deg = Round(Draw(rng, r.sun_azimuth_deg));
    e["sun_elevation_deg"] = *env.sun_elevation_deg;
    if (env.sun_azimuth_deg) e["sun_azimuth_deg"] = *env.sun_azimuth_deg;
  }
  if (r.sun_intensity.given)
    e["sun_intensity"] = env.sun_intensity = Round(Draw(rng, r.sun_intensity), 1e4);
  if (r.ambient.given) e["ambient"] = env.ambient = Round(Draw(rng, r.ambient), 1e4);
  if (!r.grounds.empty()) {
    env.ground = r.grounds[rng.UniformInt(0, static_cast<std::int64_t>(r.grounds.size()) - 1)];
    e["ground"] = env.ground;
  }
  if (r.ground_tint) {
    for (int i = 0; i < 3; ++i) {
      env.ground_tint[i] = Round(rng.Uniform(r.ground_tint_min[i], r.ground_tint_max[i]), 1e4);
    }
    e["ground_tint"] = Vec(env.ground_tint, 1e4);
  }
  if (!e.empty()) drawn["environment"] = e;
}

}  // namespace

StatusOr<Scenario> SequenceScenario(const DatagenSpec& spec, std::uint64_t seed, int k,
                                    Json& drawn) {
  Rng rng(seed, "datagen.sequence", std::to_string(k));
  Scenario s = spec.scenario;
  const DatagenRandomization& r = spec.randomize;
  s.seed = rng.NextU64() >> 11;  // the run's own streams (wind, injectors)
  drawn["run_seed"] = s.seed;
  if (!r.worlds.empty()) {
    s.world_file = r.worlds[rng.UniformInt(0, static_cast<std::int64_t>(r.worlds.size()) - 1)];
    drawn["world"] = s.world_file.filename().string();
  }
  for (auto& v : s.vehicles) {
    if (v.name != r.airframe_vehicle) continue;
    sim::AirframeSkin skin;
    skin.class_name = r.airframe_classes[rng.UniformInt(
        0, static_cast<std::int64_t>(r.airframe_classes.size()) - 1)];
    if (r.airframe_size_m.given) skin.size_m = Round(Draw(rng, r.airframe_size_m), 1e4);
    drawn["airframe"] = skin.class_name;
    drawn["airframe_size_m"] = skin.size_m;
    v.airframe = skin;
  }
  for (auto& v : s.vehicles) {
    if (v.name != r.livery_vehicle) continue;
    for (int i = 0; i < 3; ++i) v.livery_rgb[i] = rng.Uniform(r.livery_min[i], r.livery_max[i]);
    drawn["livery"] = Vec(v.livery_rgb, 1e4);
    v.livery_rgb = Vec3(Round(v.livery_rgb.x(), 1e4), Round(v.livery_rgb.y(), 1e4),
                        Round(v.livery_rgb.z(), 1e4));
  }
  const std::string capture_vehicle = spec.camera.substr(0, spec.camera.find('/'));
  for (size_t ci = 0; ci < s.controllers.size(); ++ci) {
    ControllerConfig& c = s.controllers[ci];
    if (c.vehicle != capture_vehicle) continue;
    Vec3& offset = c.formation.offset_leader_frame;
    for (int i = 0; i < 3; ++i) {
      if (r.offset[i].given) offset[i] = Draw(rng, r.offset[i]);
    }
    drawn["offset"] = Vec(offset);
    if (spec.flight == "path") FlyOffsetPath(s, ci);
    break;
  }
  if (r.speed.given) {
    const double speed = Draw(rng, r.speed);
    drawn["speed_mps"] = Round(speed);
    for (auto& v : s.vehicles) {
      for (auto& w : v.path) w.speed_mps = speed;
    }
  }
  for (auto& c : s.cameras) {
    if (c.vehicle + "/" + c.name != spec.camera) continue;
    if (r.fovy_deg.given) c.mount.fovy_deg = Draw(rng, r.fovy_deg);
    if (r.camera_pitch_deg.given) c.mount.rpy_deg.y() = Draw(rng, r.camera_pitch_deg);
    drawn["fovy_deg"] = Round(c.mount.fovy_deg);
    drawn["camera_rpy_deg"] = Vec(c.mount.rpy_deg);
    c.rate_hz = spec.frame_rate_hz;
    c.depth = c.depth || spec.depth;
    c.segmentation = true;
    Json injectors = Json::array();
    for (const InjectorTemplate& t : r.injectors) {
      if (!rng.Bernoulli(t.probability)) continue;
      StatusOr<InjectorConfig> inj = DrawInjector(spec, t, rng);
      if (!inj.ok()) return inj.status();
      c.injectors.push_back(std::move(inj.value()));
      injectors.push_back(t.type);
    }
    drawn["injectors"] = injectors;
  }
  DrawEnvironment(r, rng, s.environment, drawn);
  if (spec.msaa_samples) s.msaa_samples = spec.msaa_samples;
  s.output.video = false;
  s.duration_s = spec.warmup_s + (spec.frames_per_sequence + 1) / spec.frame_rate_hz;
  return s;
}

// Yaw, pitch, roll (ZYX, degrees) of the object in the camera's
// forward-left-up frame (x along the optical axis, y left, z up): zero for an
// object flying level, straight away from a level camera.
}  // namespace uavtb::workflows::datagen_internal
