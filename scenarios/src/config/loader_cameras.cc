// Scenario loader, part of Parser (loader_parser.h): Cameras: `cameras` items, their `perception`
// blocks, infrared options and injector chains.
#include <algorithm>
#include <string>

#include "loader_airframe.h"
#include "loader_parser.h"
#include "loader_perception.h"
#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/loader.h"

namespace uavtb::scenarios::loader_internal {

void Parser::ParseCamera(const Value& item) {
  const std::optional<Map> m =
      Map::Open(item,
                {"name", "vehicle", "mode", "ir", "mount", "fovy_deg", "width", "height", "rate_hz",
                 "depth", "segmentation", "injectors", "perception"},
                {"name", "vehicle"});
  if (!m) return;
  CameraConfig c;
  c.line = item.line();
  m->ReadName("name", c.name);
  c.vehicle = ReadVehicleRef(*m->Get("vehicle"));
  if (doc_.failed()) return;
  if (const CameraConfig* first = FindCamera(c.vehicle, c.name)) {
    m->Get("name")->Fail("duplicate camera '" + c.name + "' on vehicle '" + c.vehicle +
                         "' (first at " + LineRef(first->line) + ")");
    return;
  }
  c.mount.name = c.name;
  if (auto mount = m->Get("mount")) {
    if (const std::optional<Map> mm = Map::Open(*mount, {"position", "rpy_deg"})) {
      mm->Read("position", c.mount.pos_body);
      mm->Read("rpy_deg", c.mount.rpy_deg, Closed(-180, 180));
    }
  }
  std::string mode = "rgb";
  m->ReadChoice("mode", mode, {"rgb", "ir"}, "camera mode");
  if (mode == "ir") {
    c.ir = ParseIr(*m);
    // A FLIR Quark class core: 640 x 512, 32 degrees horizontal.
    c.mount.width = 640;
    c.mount.height = 512;
    c.mount.fovy_deg = kIrDefaultFovyDeg;
  } else if (m->Has("ir")) {
    m->Get("ir")->Fail("ir options need mode: ir");
  }
  m->Read("fovy_deg", c.mount.fovy_deg, Exclusive(1, 179));
  m->Read("width", c.mount.width, Closed(16, 4096));
  m->Read("height", c.mount.height, Closed(16, 4096));
  ReadRate(*m, "rate_hz", c.rate_hz);
  m->Read("depth", c.depth);
  m->Read("segmentation", c.segmentation);
  if (auto injectors = m->Get("injectors")) {
    const std::vector<Value> items = injectors->AsList().value_or(std::vector<Value>{});
    for (const Value& item : items) {
      if (doc_.failed()) break;
      ParseInjector(item, c.injectors.emplace_back());
    }
    CheckChainOrder(items, c.injectors);
    for (size_t i = 0; i < items.size() && i < c.injectors.size() && !doc_.failed(); ++i) {
      CheckOcclusionTarget(items[i], c.injectors[i], c);
      if (const auto* lens = std::get_if<render::LensDistortionOptions>(&c.injectors[i].options)) {
        const Status fits = lens->ValidateFor(
            render::CameraModel::FromFovy(c.mount.fovy_deg, c.mount.width, c.mount.height));
        if (!fits.ok()) items[i].Fail(fits.message());
      }
    }
  }
  if (auto block = m->Get("perception")) c.perception = ParsePerception(*block, c);
  s_.cameras.push_back(std::move(c));
}

PerceptionConfig Parser::ParsePerception(const Value& block, const CameraConfig& camera) {
  PerceptionConfig p;
  Keys allowed = {"pipeline", "latency_ms", "target", "detector", "tracker", "adapt"};
  for (const Keys* keys : {&ColorBlobKeys(), &LeaderMomentsKeys(), &LandingSpotKeys()}) {
    allowed.insert(allowed.end(), keys->begin(), keys->end());
  }
  const std::optional<Map> m = Map::Open(block, allowed);
  if (!m) return p;
  m->ReadChoice("pipeline", p.pipeline, {"color_blob", "leader_moments", "landing_spot"},
                "perception pipeline");
  m->Read("latency_ms", p.latency_ms, kNonNegative);
  if (doc_.failed()) return p;
  // A leader pipeline looks for a vehicle; landing_spot for ground.
  if (p.leader()) {
    const std::optional<Value> target = m->Get("target");
    if (!target) {
      doc_.Fail(m->self().line(), m->self().path() + ".target", "required key is missing");
      return p;
    }
    p.target = ReadVehicleRef(*target);
    if (!doc_.failed() && p.target == camera.vehicle) {
      target->Fail("target must be a vehicle other than the camera's own ('" + camera.vehicle +
                   "')");
    }
  }
  // Each pipeline's own keys; `tracker` (the Kalman filter) is shared by
  // the leader pipelines, `stabilizer` by leader_moments and landing_spot.
  const bool moments = p.pipeline == "leader_moments", landing = p.pipeline == "landing_spot";
  std::vector<std::string_view> foreign;
  const auto add = [&foreign](const Keys& keys) {
    foreign.insert(foreign.end(), keys.begin(), keys.end());
  };
  if (!moments) add(LeaderMomentsKeys());
  if (moments || landing) add(ColorBlobKeys());
  if (!landing) add(LandingSpotKeys());
  if (landing) foreign.insert(foreign.end(), {"target", "detector", "tracker", "adapt"});
  for (const std::string_view key : foreign) {
    if (landing && key == "stabilizer") continue;
    if (m->Has(key) && !doc_.failed()) {
      m->Get(key)->Fail("key '" + std::string(key) + "' is not used by pipeline " + p.pipeline);
    }
  }
  if (moments) {
    ReadLeaderMoments(*m, base_dir_, p.leader_moments);
    return p;
  }
  if (landing) {
    ReadLandingSpot(*m, camera.ir.has_value(), p.landing_spot);
    return p;
  }
  if (camera.ir && !doc_.failed()) {
    block.Fail("perception pipeline color_blob needs a colour camera (mode: rgb)");
  }
  perception::ColorBlobPipelineOptions& o = p.color_blob;
  ReadFields(*m, "detector", kDetectorFields, o.detector);
  CheckOptions(*m, "detector", o.detector.Validate());
  ReadFields(*m, "tracker", kTrackerFields, o.tracker);
  CheckOptions(*m, "tracker", o.tracker.Validate());
  ReadFields(*m, "adapt", kAdaptFields, o.adapt);
  CheckOptions(*m, "adapt", o.adapt.Validate());
  ReadFields(*m, "figure_ground", kFigureGroundFields, o.figure_ground);
  CheckOptions(*m, "figure_ground", o.figure_ground.Validate());
  m->Read("confirm_frames", o.confirm_frames, Closed(1, 30));
  m->Read("partial_width", o.partial_width, Closed(0, 1));
  if (!doc_.failed() && !o.Validate().ok()) block.Fail(o.Validate().message());
  return p;
}

render::IrOptions Parser::ParseIr(const Map& camera) {
  render::IrOptions o;
  if (const std::optional<Map> m = ReadFieldsWithAgc(camera, o)) {
    std::string agc = o.agc == render::IrOptions::Agc::kFixed ? "fixed" : "linear";
    m->ReadChoice("agc", agc, {"linear", "fixed"}, "agc");
    o.agc = agc == "fixed" ? render::IrOptions::Agc::kFixed : render::IrOptions::Agc::kLinear;
    CheckOptions(camera, "ir", o.Validate());
  }
  return o;
}

std::optional<Map> Parser::ReadFieldsWithAgc(const Map& camera, render::IrOptions& o) {
  const std::optional<Value> block = camera.Get("ir");
  if (!block) return std::nullopt;
  return ReadFieldsInline(*block, {"agc"}, std::span<const Field<render::IrOptions>>(kIrFields), o);
}

// An occlusion target is a vehicle or actor the camera can see (not its carrier).
void Parser::CheckOcclusionTarget(const Value& item, const InjectorConfig& inj,
                                  const CameraConfig& c) {
  const auto* o = std::get_if<render::OcclusionOptions>(&inj.options);
  if (o == nullptr || o->target.empty()) return;
  const std::optional<Value> key = item.Peek("target");
  std::vector<std::string> names;
  for (const VehicleConfig& v : s_.vehicles) {
    if (v.name != c.vehicle) names.push_back(v.name);
  }
  for (const sim::ActorSpec& a : s_.actors) names.push_back(a.name);
  if (std::find(names.begin(), names.end(), o->target) == names.end()) {
    key->Fail("occlusion target '" + o->target + "' is not a vehicle or actor this camera sees" +
              SuggestionSuffix(o->target, Views(names)));
  }
}

}  // namespace uavtb::scenarios::loader_internal
