// Scenario loader, part of Parser (loader_parser.h): vehicles, their paths
// and navigation, actors, and the wind.
#include <algorithm>

#include "loader_airframe.h"
#include "loader_parser.h"
#include "uavtb/scenarios/loader.h"

namespace uavtb::scenarios::loader_internal {

namespace fs = std::filesystem;

// `wind: calm` turns the wind off; a mapping overrides sim::WindOptions.
void Parser::ParseWind(const Map& top) {
  const std::optional<Value> v = top.Get("wind");
  if (!v || doc_.failed()) return;
  if (v->node().IsScalar()) {
    if (v->AsString() == "calm") {
      s_.wind.reset();
    } else {
      v->Fail("expected a mapping or 'calm', got " + v->Describe());
    }
    return;
  }
  sim::WindOptions wind;
  ReadFields(top, "wind", kWindFields, wind);
  CheckOptions(top, "wind", wind.Validate());
  s_.wind = wind;
}

// `navigation: {model: truth | gnss_ins, <its keys>}` over `base` (the
// scenario's for a vehicle's own block); nullopt when the key is absent.
// A model other than `base`'s starts from that model's defaults.
std::optional<sim::NavigationOptions> Parser::ParseNavigation(const Map& parent,
                                                              const sim::NavigationOptions& base) {
  const std::optional<Value> block = parent.Get("navigation");
  if (!block || doc_.failed()) return std::nullopt;
  Keys keys = {"model"};
  for (const auto& f : kNavigationFields) keys.push_back(f.key);
  const std::optional<Map> m = Map::Open(*block, keys);
  if (!m) return std::nullopt;
  sim::NavigationOptions nav = base;
  if (m->Has("model")) {
    std::string model = sim::NavigationModelName(base.model);
    m->ReadChoice("model", model, {"truth", "gnss_ins"}, "navigation model");
    const auto chosen = model == "truth" ? sim::NavigationOptions::Model::kTruth
                                         : sim::NavigationOptions::Model::kGnssIns;
    if (chosen != base.model) {
      nav = sim::NavigationOptions{};
      nav.model = chosen;
    }
  }
  if (nav.model == sim::NavigationOptions::Model::kTruth) {
    for (const auto& f : kNavigationFields) {
      if (m->Has(f.key) && !doc_.failed()) {
        m->Get(f.key)->Fail("key '" + std::string(f.key) +
                            "' is not used by navigation model truth (the vehicle knows its "
                            "state exactly)");
      }
    }
    return nav;
  }
  yaml_reader::ReadFieldValues(
      *m, std::span<const yaml_reader::Field<sim::NavigationOptions>>(kNavigationFields), nav);
  CheckOptions(parent, "navigation", nav.Validate());
  return nav;
}

std::vector<sim::Waypoint> Parser::ParsePath(const Value& list) {
  std::vector<sim::Waypoint> path;
  for (const Value& item : list.AsList().value_or(std::vector<Value>{})) {
    const std::optional<Map> m = Map::Open(item, {"position", "speed"}, {"position"});
    if (!m) break;
    sim::Waypoint wp;
    m->Read("position", wp.p_world);
    m->Read("speed", wp.speed_mps, AboveUpTo(0, 30));
    path.push_back(wp);
  }
  return path;
}

void Parser::ParseVehicle(const Value& item) {
  const std::optional<Map> m = Map::Open(
      item, {"name", "type", "start", "livery", "airframe", "autopilot", "navigation", "path"},
      {"name", "start"});
  if (!m) return;
  VehicleConfig v;
  v.line = item.line();
  m->ReadName("name", v.name);
  RejectReservedName(*m->Get("name"), v.name);
  if (const VehicleConfig* first = FindVehicle(v.name)) {
    m->Get("name")->Fail("duplicate vehicle name '" + v.name + "' (first at " +
                         LineRef(first->line) + ")");
    return;
  }
  m->ReadChoice("type", v.type, {"quadrotor"}, "vehicle type");
  if (const std::optional<Map> start =
          Map::Open(*m->Get("start"), {"position", "yaw_deg"}, {"position"})) {
    start->Read("position", v.start_pos);
    start->Read("yaw_deg", v.start_yaw_deg, Closed(-360, 360));
  }
  m->Read("livery", v.livery_rgb, kUnit);
  v.airframe = ReadAirframeSkin(*m);
  ReadFields(*m, "autopilot", kAutopilotFields, v.autopilot);
  CheckOptions(*m, "autopilot", v.autopilot.Validate());
  v.navigation = ParseNavigation(*m, s_.navigation);
  if (auto path = m->Get("path")) v.path = ParsePath(*path);
  s_.vehicles.push_back(std::move(v));
}

// `layout:` and `crowd:`, the seeded actors (sim/layout.h); drawn per run
// seed when the world is built, so only their options are checked here.
void Parser::ParseLayout(const Map& top) {
  if (top.Has("layout") && !doc_.failed()) {
    sim::LandingAreaOptions layout;
    ReadFields(top, "layout", kLandingAreaFields, layout);
    CheckOptions(top, "layout", layout.Validate());
    s_.layout = layout;
  }
  if (top.Has("crowd") && !doc_.failed()) {
    sim::CrowdOptions crowd;
    ReadFields(top, "crowd", kCrowdFields, crowd);
    CheckOptions(top, "crowd", crowd.Validate());
    s_.crowd = crowd;
  }
}

void Parser::ParseActor(const Value& item) {
  const std::optional<Map> m =
      Map::Open(item, {"name", "shape", "size", "rgb", "airframe", "path", "category",
                       "temperature_k", "texture"},
                {"name", "path"});
  if (!m) return;
  sim::ActorSpec a;
  m->ReadName("name", a.name);
  RejectReservedName(*m->Get("name"), a.name);
  const bool taken = FindVehicle(a.name) != nullptr ||
                     std::any_of(s_.actors.begin(), s_.actors.end(),
                                 [&](const sim::ActorSpec& b) { return b.name == a.name; });
  if (taken) {
    m->Get("name")->Fail("name '" + a.name + "' is already used by a vehicle or actor");
    return;
  }
  m->ReadChoice("shape", a.shape, {"box", "sphere", "cylinder", "capsule"}, "actor shape");
  m->Read("size", a.size, kPositive);
  m->Read("rgb", a.rgb, kUnit);
  m->ReadChoice("category", a.category,
                {"obstacle", "person", "car", "building", "tree", "fence", "ground"},
                "actor category");
  m->Read("temperature_k", a.temperature_k, kPositive);
  m->ReadChoice("texture", a.texture,
                Keys(std::begin(sim::kActorTextures), std::end(sim::kActorTextures)),
                "actor texture");
  a.airframe = ReadAirframeSkin(*m);
  for (const char* key : {"shape", "size"}) {
    if (a.airframe && m->Has(key) && !doc_.failed()) {
      m->Get(key)->Fail(std::string(key) + " does not apply to an actor with an airframe");
    }
  }
  const Value path = *m->Get("path");
  const std::optional<std::vector<Value>> points = path.AsList();
  if (points && points->empty()) path.Fail("path must list at least one point");
  for (const Value& point : points.value_or(std::vector<Value>{})) {
    const std::optional<Map> p = Map::Open(point, {"t", "position", "rpy_deg"}, {"t", "position"});
    if (!p) return;
    double t = 0;
    p->Read("t", t);
    if (doc_.failed()) return;
    if (a.times_s.empty() && t != 0) {
      p->Get("t")->Fail("the first t must be 0, got " + FormatNumber(t));
    } else if (!a.times_s.empty() && t <= a.times_s.back()) {
      p->Get("t")->Fail("t must be > the previous t (" + FormatNumber(a.times_s.back()) +
                        "), got " + FormatNumber(t));
    }
    Vec3 pos = Vec3::Zero();
    p->Read("position", pos);
    ReadPathOrientation(*p, a.times_s.size(), a);
    a.times_s.push_back(t);
    a.positions.push_back(pos);
  }
  s_.actors.push_back(std::move(a));
}

// A rate in (0, 1000] Hz that the physics step can sample.
}  // namespace uavtb::scenarios::loader_internal
