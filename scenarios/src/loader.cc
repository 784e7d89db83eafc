// Scenario loader and validator: YAML text -> Scenario, every key documented in
// docs/scenarios.md. Sections are parsed in a fixed order (top level, files,
// vehicles, actors, cameras, controllers, events, expectations, output) so a
// reference can only name something already validated; the first problem
// found is the one reported.
#include "uavtb/scenarios/loader.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "injector_registry.h"
#include "loader_airframe.h"
#include "loader_environment.h"
#include "loader_perception.h"
#include "option_fields.h"
#include "yaml_reader.h"

namespace uavtb::scenarios {

extern const char* const kDefaultScenarioYaml;

namespace {

namespace fs = std::filesystem;
using yaml_reader::Above;
using yaml_reader::AboveUpTo;
using yaml_reader::AtLeast;
using yaml_reader::Closed;
using yaml_reader::Document;
using yaml_reader::Exclusive;
using yaml_reader::Field;
using yaml_reader::FormatNumber;
using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::Range;
using yaml_reader::ReadFields;
using yaml_reader::ReadFieldsInline;
using yaml_reader::SuggestionSuffix;
using yaml_reader::Value;

constexpr char kDefaultSourceName[] = "<default:scenarios/leader_follower.yaml>";
constexpr char kDefaultVehicleTemplate[] = "quadrotor.xml";
// 32 degrees horizontal on a 640 x 512 sensor: 2 atan(tan(16 deg) * 512 / 640).
constexpr double kIrDefaultFovyDeg = 25.8398;
using namespace option_fields;  // NOLINT: the tables and ranges read as a schema

Keys Views(const std::vector<std::string>& names) { return Keys(names.begin(), names.end()); }

std::string LineRef(int line) { return "line " + std::to_string(line); }

class Parser {
 public:
  Parser(Document& doc, fs::path base_dir) : doc_(doc), base_dir_(std::move(base_dir)) {}

  std::optional<Scenario> Parse(const Value& root) {
    const std::optional<Map> top =
        Map::Open(root,
                  {"name", "description", "tags", "seed", "seeds", "duration", "physics_dt",
                   "metrics_after", "world", "vehicle_template", "wind", "environment",
                   "msaa_samples", "vehicles", "actors", "cameras", "controllers", "events", "expectations",
                   "output"},
                  {"name", "duration", "world", "vehicles"});
    if (!top) return std::nullopt;
    ParseRun(*top);
    s_.world_file = ResolveFile(*top, "world", "world", "");
    s_.vehicle_template =
        ResolveFile(*top, "vehicle_template", "vehicle template", kDefaultVehicleTemplate);
    ParseWind(*top);
    ReadEnvironment(*top, doc_.failed() ? fs::path() : s_.world_file, s_.environment);
    if (top->Has("msaa_samples")) {
      int samples = 0;
      top->Read("msaa_samples", samples, yaml_reader::Closed(0, 16));
      s_.msaa_samples = samples;
    }
    ForEach(*top, "vehicles", true, &Parser::ParseVehicle);
    ForEach(*top, "actors", false, &Parser::ParseActor);
    ForEach(*top, "cameras", false, &Parser::ParseCamera);
    ForEach(*top, "controllers", false, &Parser::ParseController);
    ForEach(*top, "events", false, &Parser::ParseEvent);
    ForEach(*top, "expectations", false, &Parser::ParseExpectation);
    ParseOutput(top->Get("output"));
    if (doc_.failed()) return std::nullopt;
    return std::move(s_);
  }

 private:
  // name, seeds, times.
  void ParseRun(const Map& m) {
    m.ReadName("name", s_.name, /*allow_dash=*/true);
    m.Read("description", s_.description);
    if (auto list = m.Get("tags")) {
      for (const Value& item : list->AsList().value_or(std::vector<Value>{})) {
        const std::optional<std::string> tag = item.AsString();
        if (!tag) return;
        if (!yaml_reader::IsIdentifier(*tag, /*allow_dash=*/true)) {
          item.Fail("a tag is a name ([A-Za-z0-9_-]+), got '" + *tag + "'");
          return;
        }
        s_.tags.push_back(*tag);
      }
    }
    m.Read("seed", s_.seed);
    if (auto list = m.Get("seeds")) {
      for (const Value& item : list->AsList().value_or(std::vector<Value>{})) {
        const std::optional<std::uint64_t> seed = item.AsUint64();
        if (!seed) return;
        if (std::find(s_.seeds.begin(), s_.seeds.end(), *seed) != s_.seeds.end()) {
          item.Fail("seed " + std::to_string(*seed) + " is listed twice");
          return;
        }
        s_.seeds.push_back(*seed);
      }
      if (s_.seeds.empty()) list->Fail("seeds must list at least one seed");
    }
    m.Read("duration", s_.duration_s, kPositive);
    m.Read("physics_dt", s_.physics_dt_s, AboveUpTo(0, 0.01));
    m.Read("metrics_after", s_.metrics_after_s, Range{0, s_.duration_s, false, true});
  }

  // `wind: calm` turns the wind off; a mapping overrides sim::WindOptions.
  void ParseWind(const Map& top) {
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

  // Absolute, else relative to the scenario's folder, else DataRoot()/worlds.
  // An absent key means `default_file`.
  fs::path ResolveFile(const Map& m, std::string_view key, const std::string& what,
                       const std::string& default_file) {
    std::string file = default_file;
    const std::optional<Value> v = m.Get(key);
    if (v) file = v->AsString().value_or("");
    if (doc_.failed()) return {};
    const fs::path p(file);
    std::vector<fs::path> candidates;
    if (p.is_absolute()) {
      candidates = {p};
    } else {
      candidates = {base_dir_ / p, DataRoot() / "worlds" / p};
    }
    std::string looked;
    for (fs::path& c : candidates) {
      c = c.lexically_normal();
      std::error_code ec;
      if (!file.empty() && fs::is_regular_file(c, ec)) return c;
      looked += (looked.empty() ? "" : ", ") + c.string();
    }
    const std::string what_failed =
        what + " file '" + file + "' not found (looked in " + looked + ")";
    if (v) {
      v->Fail(what_failed);
    } else {
      doc_.Fail(m.self().line(), std::string(key), what_failed);
    }
    return {};
  }

  // Parses every item of list `key` with `parse`; `at_least_one` for required lists.
  void ForEach(const Map& m, std::string_view key, bool at_least_one,
               void (Parser::*parse)(const Value&)) {
    const std::optional<Value> list = m.Get(key);
    if (!list || doc_.failed()) return;
    const std::optional<std::vector<Value>> items = list->AsList();
    if (!items) return;
    if (at_least_one && items->empty()) list->Fail(std::string(key) + " must not be empty");
    for (const Value& item : *items) {
      if (doc_.failed()) return;
      (this->*parse)(item);
    }
  }

  static std::vector<sim::Waypoint> ParsePath(const Value& list) {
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

  void ParseVehicle(const Value& item) {
    const std::optional<Map> m =
        Map::Open(item, {"name", "type", "start", "livery", "airframe", "autopilot", "path"},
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
    if (auto path = m->Get("path")) v.path = ParsePath(*path);
    s_.vehicles.push_back(std::move(v));
  }

  void ParseActor(const Value& item) {
    const std::optional<Map> m =
        Map::Open(item, {"name", "shape", "size", "rgb", "airframe", "path"}, {"name", "path"});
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
      const std::optional<Map> p =
          Map::Open(point, {"t", "position", "rpy_deg"}, {"t", "position"});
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

  void ParseCamera(const Value& item) {
    const std::optional<Map> m =
        Map::Open(item,
                  {"name", "vehicle", "mode", "ir", "mount", "fovy_deg", "width", "height",
                   "rate_hz", "depth", "segmentation", "injectors", "perception"},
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

  PerceptionConfig ParsePerception(const Value& block, const CameraConfig& camera) {
    PerceptionConfig p;
    Keys allowed = {"pipeline", "latency_ms", "target", "detector", "tracker"};
    allowed.insert(allowed.end(), LeaderMomentsKeys().begin(), LeaderMomentsKeys().end());
    const std::optional<Map> m = Map::Open(block, allowed, {"target"});
    if (!m) return p;
    m->ReadChoice("pipeline", p.pipeline, {"color_blob", "leader_moments"}, "perception pipeline");
    m->Read("latency_ms", p.latency_ms, kNonNegative);
    p.target = ReadVehicleRef(*m->Get("target"));
    if (!doc_.failed() && p.target == camera.vehicle) {
      m->Get("target")->Fail("target must be a vehicle other than the camera's own ('" +
                             camera.vehicle + "')");
    }
    // Each pipeline's own keys; `tracker` (the Kalman filter) is shared.
    const bool moments = p.pipeline == "leader_moments";
    const Keys& foreign = moments ? Keys{"detector"} : LeaderMomentsKeys();
    for (const std::string_view key : foreign) {
      if (m->Has(key) && !doc_.failed()) {
        m->Get(key)->Fail("key '" + std::string(key) + "' is not used by pipeline " + p.pipeline);
      }
    }
    if (moments) {
      ReadLeaderMoments(*m, base_dir_, p.leader_moments);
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
    if (!doc_.failed() && !o.Validate().ok()) block.Fail(o.Validate().message());
    return p;
  }

  void ParseController(const Value& item) {
    const std::optional<Map> m =
        Map::Open(item,
                  {"type", "vehicle", "camera", "leader", "source", "radio", "gimbal", "rate_hz",
                   "offset", "gains", "limits", "lost"},
                  {"vehicle"});
    if (!m) return;
    ControllerConfig c;
    c.line = item.line();
    m->ReadChoice("type", c.type, {"formation"}, "controller type");
    const Value vehicle = *m->Get("vehicle");
    c.vehicle = ReadVehicleRef(vehicle);
    if (doc_.failed()) return;
    if (const ControllerConfig* other = FindController(c.vehicle)) {
      vehicle.Fail("vehicle '" + c.vehicle + "' already has a controller (at " +
                   LineRef(other->line) + ")");
      return;
    }
    if (const VehicleConfig* v = FindVehicle(c.vehicle); !v->path.empty()) {
      vehicle.Fail("vehicle '" + c.vehicle + "' flies a path (vehicle at " + LineRef(v->line) +
                   "); a vehicle with a controller must not also have one");
      return;
    }
    ReadLeaderLink(*m, c);
    if (!ParseControllerLeader(*m, c)) return;
    ReadRate(*m, "rate_hz", c.rate_hz);
    m->Read("offset", c.formation.offset_leader_frame);
    ReadFields(*m, "gains", kGainFields, c.formation);
    ReadFields(*m, "limits", kLimitFields, c.formation);
    ReadFields(*m, "lost", kLostFields, c.formation);
    if (const Status st = c.formation.Validate(); !doc_.failed() && !st.ok()) {
      item.Fail(st.message());
    }
    s_.controllers.push_back(std::move(c));
  }

  // The camera (required unless the controller follows the radio alone)
  // and the leader it follows (the camera's target; required without one).
  bool ParseControllerLeader(const Map& m, ControllerConfig& c) {
    const bool radio_only = c.source == control::LeaderSource::kRadio;
    if (const std::optional<Value> camera = m.Get("camera")) {
      c.camera = camera->AsString().value_or("");
      const CameraConfig* cam = FindCamera(c.vehicle, c.camera);
      if (!doc_.failed() && !cam) {
        camera->Fail("camera '" + c.camera + "' is not defined on vehicle '" + c.vehicle + "'" +
                     SuggestionSuffix(c.camera, Views(CameraNamesOn(c.vehicle))));
        return false;
      }
      if (!doc_.failed() && !cam->perception && !radio_only) {
        camera->Fail("camera '" + c.vehicle + "/" + c.camera + "' has no perception block");
        return false;
      }
      if (!doc_.failed() && cam->perception) c.leader = cam->perception->target;
    } else if (!radio_only || c.gimbal) {
      doc_.Fail(m.self().line(), m.self().path() + ".camera", "required key is missing");
      return false;
    }
    if (const std::optional<Value> leader = m.Get("leader")) {
      const std::string name = ReadVehicleRef(*leader);
      if (!doc_.failed() && !c.leader.empty() && name != c.leader) {
        leader->Fail("leader '" + name + "' is not the camera's target ('" + c.leader + "')");
      }
      c.leader = name;
    } else if (c.leader.empty() && !doc_.failed()) {
      doc_.Fail(m.self().line(), m.self().path() + ".leader", "required key is missing");
    }
    if (!doc_.failed() && c.leader == c.vehicle) {
      m.Get("leader")->Fail("leader must be a vehicle other than the controller's own");
    }
    return !doc_.failed();
  }

  void ParseEvent(const Value& item) {
    const Keys types = {"path_change", "camera_blackout", "leader_loss", "radio_loss"};
    const std::optional<Value> type_value = item.Peek("type");
    if (!type_value) {
      // Reports "not a mapping" or the missing key.
      Map::Open(item, {"type"}, {"type"});
      return;
    }
    const std::string type = type_value->AsString().value_or("");
    EventConfig e;
    e.line = item.line();
    if (type == "path_change") {
      e.type = EventConfig::Type::kPathChange;
      const std::optional<Map> m =
          Map::Open(item, {"type", "at", "vehicle", "path"}, {"at", "vehicle", "path"});
      if (!m) return;
      m->Read("at", e.at_s, Range{0, s_.duration_s, false, true});
      const Value vehicle = *m->Get("vehicle");
      e.vehicle = ReadVehicleRef(vehicle);
      if (!doc_.failed() && FindController(e.vehicle)) {
        vehicle.Fail("vehicle '" + e.vehicle +
                     "' is flown by a controller; path_change needs a vehicle that flies a path");
      }
      e.path = ParsePath(*m->Get("path"));
      if (!doc_.failed() && e.path.empty()) m->Get("path")->Fail("path must not be empty");
    } else if (type == "camera_blackout" || type == "leader_loss") {
      const bool blackout = type == "camera_blackout";
      e.type = blackout ? EventConfig::Type::kCameraBlackout : EventConfig::Type::kLeaderLoss;
      const std::string_view target = blackout ? "camera" : "vehicle";
      const std::optional<Map> m =
          Map::Open(item, {"type", target, "from", "to"}, {target, "from", "to"});
      if (!m) return;
      if (blackout) {
        e.camera = ReadCameraRef(*m->Get("camera"));
      } else {
        e.vehicle = ReadVehicleRef(*m->Get("vehicle"));
      }
      m->Read("from", e.from_s, Range{0, s_.duration_s, false, true});
      m->Read("to", e.to_s, Closed(0, s_.duration_s));
      if (!doc_.failed() && e.to_s <= e.from_s) {
        m->Get("to")->Fail("to must be > from (" + FormatNumber(e.from_s) + "), got " +
                           FormatNumber(e.to_s));
      }
    } else if (type == "radio_loss") {
      e.type = EventConfig::Type::kRadioLoss;
      const std::optional<Map> m =
          Map::Open(item, {"type", "vehicle", "from", "to"}, {"from", "to"});
      if (!m) return;
      if (const std::optional<Value> vehicle = m->Get("vehicle")) {
        e.vehicle = ReadVehicleRef(*vehicle);
        const ControllerConfig* c = doc_.failed() ? nullptr : FindController(e.vehicle);
        if (!doc_.failed() && (c == nullptr || !c->radio)) {
          vehicle->Fail("vehicle '" + e.vehicle + "' receives no radio (no controller with a radio block)");
        }
      }
      m->Read("from", e.from_s, Range{0, s_.duration_s, false, true});
      m->Read("to", e.to_s, Closed(0, s_.duration_s));
      if (!doc_.failed() && e.to_s <= e.from_s) {
        m->Get("to")->Fail("to must be > from (" + FormatNumber(e.from_s) + "), got " +
                           FormatNumber(e.to_s));
      }
    } else if (!doc_.failed()) {
      type_value->Fail("unknown event type '" + type + "'" + SuggestionSuffix(type, types));
    }
    if (!doc_.failed()) s_.events.push_back(std::move(e));
  }

  void ParseExpectation(const Value& item) {
    const std::optional<Map> m = Map::Open(item, {"metric", "min", "max"}, {"metric"});
    if (!m) return;
    ExpectationConfig x;
    x.line = item.line();
    m->ReadChoice("metric", x.metric, Views(KnownMetrics()), "metric");
    m->Read("min", x.min);
    m->Read("max", x.max);
    if (doc_.failed()) return;
    if (!x.min && !x.max) {
      item.Fail("an expectation needs min, max or both");
    } else if (x.min && x.max && *x.min > *x.max) {
      m->Get("min")->Fail("min (" + FormatNumber(*x.min) + ") must be <= max (" +
                          FormatNumber(*x.max) + ")");
    }
    s_.expectations.push_back(std::move(x));
  }

  void ParseOutput(const std::optional<Value>& block) {
    if (block) {
      const std::optional<Map> m = Map::Open(*block, {"video", "record_rate_hz", "video_camera"});
      if (!m) return;
      m->Read("video", s_.output.video);
      ReadRate(*m, "record_rate_hz", s_.output.record_rate_hz);
      if (auto camera = m->Get("video_camera")) s_.output.video_camera = ReadCameraRef(*camera);
    }
    if (s_.output.video_camera.empty()) {
      for (const CameraConfig& c : s_.cameras) {
        if (c.perception) {
          s_.output.video_camera = c.vehicle + "/" + c.name;
          break;
        }
      }
    }
  }

  // A rate in (0, 1000] Hz that the physics step can sample.
  void ReadRate(const Map& m, std::string_view key, double& out) {
    m.Read(key, out, kRate);
    const double physics_hz = 1.0 / s_.physics_dt_s;
    if (auto v = m.Get(key); v && !doc_.failed() && out > physics_hz * (1 + 1e-9)) {
      v->Fail(std::string(key) + " " + FormatNumber(out) + " is faster than the physics rate (" +
              FormatNumber(physics_hz) + " Hz, physics_dt " + FormatNumber(s_.physics_dt_s) + ")");
    }
  }

  // An options struct's own Validate(), reported at its block (or, when the
  // block is absent, at the mapping that would hold it).
  void CheckOptions(const Map& parent, std::string_view key, const Status& status) {
    if (doc_.failed() || status.ok()) return;
    if (auto block = parent.Get(key)) {
      block->Fail(status.message());
    } else {
      const Value& at = parent.self();
      doc_.Fail(at.line(), at.path() + "." + std::string(key), status.message());
    }
  }

  render::IrOptions ParseIr(const Map& camera) {
    render::IrOptions o;
    if (const std::optional<Map> m = ReadFieldsWithAgc(camera, o)) {
      std::string agc = o.agc == render::IrOptions::Agc::kFixed ? "fixed" : "linear";
      m->ReadChoice("agc", agc, {"linear", "fixed"}, "agc");
      o.agc = agc == "fixed" ? render::IrOptions::Agc::kFixed : render::IrOptions::Agc::kLinear;
      CheckOptions(camera, "ir", o.Validate());
    }
    return o;
  }

  static std::optional<Map> ReadFieldsWithAgc(const Map& camera, render::IrOptions& o) {
    const std::optional<Value> block = camera.Get("ir");
    if (!block) return std::nullopt;
    return ReadFieldsInline(*block, {"agc"}, std::span<const Field<render::IrOptions>>(kIrFields),
                            o);
  }

  // An occlusion target is a vehicle or actor the camera can see (not its carrier).
  void CheckOcclusionTarget(const Value& item, const InjectorConfig& inj, const CameraConfig& c) {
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

  std::string ReadVehicleRef(const Value& v) {
    std::string name = v.AsString().value_or("");
    if (!doc_.failed() && !FindVehicle(name)) {
      std::vector<std::string> names;
      for (const VehicleConfig& x : s_.vehicles) names.push_back(x.name);
      v.Fail("vehicle '" + name + "' is not defined" + SuggestionSuffix(name, Views(names)));
    }
    return name;
  }

  // "<vehicle>/<camera>".
  std::string ReadCameraRef(const Value& v) {
    std::string ref = v.AsString().value_or("");
    if (doc_.failed()) return ref;
    const std::size_t slash = ref.find('/');
    if (slash != std::string::npos &&
        FindCamera(ref.substr(0, slash), ref.substr(slash + 1)) != nullptr) {
      return ref;
    }
    std::vector<std::string> names;
    for (const CameraConfig& c : s_.cameras) names.push_back(c.vehicle + "/" + c.name);
    v.Fail("camera '" + ref + "' is not defined (cameras are named '<vehicle>/<camera>')" +
           SuggestionSuffix(ref, Views(names)));
    return ref;
  }

  const VehicleConfig* FindVehicle(const std::string& name) const {
    for (const VehicleConfig& v : s_.vehicles) {
      if (v.name == name) return &v;
    }
    return nullptr;
  }
  const CameraConfig* FindCamera(const std::string& vehicle, const std::string& name) const {
    for (const CameraConfig& c : s_.cameras) {
      if (c.vehicle == vehicle && c.name == name) return &c;
    }
    return nullptr;
  }
  std::vector<std::string> CameraNamesOn(const std::string& vehicle) const {
    std::vector<std::string> names;
    for (const CameraConfig& c : s_.cameras) {
      if (c.vehicle == vehicle) names.push_back(c.name);
    }
    return names;
  }
  const ControllerConfig* FindController(const std::string& vehicle) const {
    for (const ControllerConfig& c : s_.controllers) {
      if (c.vehicle == vehicle) return &c;
    }
    return nullptr;
  }

  Document& doc_;
  fs::path base_dir_;
  Scenario s_;
};

Status Error(const std::string& file, int line, const std::string& what) {
  return Status::Error(InputErrorMessage(file, line, "", what));
}

}  // namespace

const std::vector<std::string>& KnownMetrics() {
  static const std::vector<std::string> kMetrics = {
      "formation_error_rms",   "formation_error_max",   "longest_lost_s",
      "time_lost_s",           "time_tracked_fraction", "range_error_rms",
      "bearing_error_rms_deg", "final_formation_error", "turn_detection_delay_s"};
  return kMetrics;
}

fs::path DataRoot() {
  if (const char* dir = std::getenv("UAVTB_DATA_DIR"); dir != nullptr && *dir != '\0') {
    return fs::path(dir);
  }
  return fs::path(UAVTB_SOURCE_DIR);
}

StatusOr<Scenario> LoadScenarioText(const std::string& yaml, const std::string& source_name,
                                    const fs::path& base_dir) {
  StatusOr<YAML::Node> parsed = yaml_reader::ParseMappingDocument(yaml, source_name);
  if (!parsed.ok()) return parsed.status();
  const YAML::Node& root = parsed.value();
  Document doc(source_name);
  std::error_code ec;
  fs::path base = fs::absolute(base_dir.empty() ? fs::path(".") : base_dir, ec).lexically_normal();
  std::optional<Scenario> s;
  try {
    s = Parser(doc, base).Parse(Value(doc, root, "", root.Mark().line + 1));
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (!s) return doc.status();
  s->source = source_name;
  return std::move(*s);
}

StatusOr<Scenario> LoadScenarioFile(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error(name, 0, "scenario file not found");
  if (!fs::is_regular_file(path, ec)) return Error(name, 0, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) return Error(name, 0, "cannot read the scenario file");
  StatusOr<Scenario> s = LoadScenarioText(text.str(), name, path.parent_path());
  if (s.ok()) s->source = path;
  return s;
}

const std::string& DefaultScenarioText() {
  static const std::string kText(kDefaultScenarioYaml);
  return kText;
}

StatusOr<Scenario> LoadDefaultScenario() {
  return LoadScenarioText(DefaultScenarioText(), kDefaultSourceName, DataRoot() / "scenarios");
}

}  // namespace uavtb::scenarios
