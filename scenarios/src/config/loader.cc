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

#include "loader_airframe.h"
#include "loader_environment.h"
#include "loader_parser.h"
#include "loader_perception.h"
#include "uavtb/scenarios/config/injector_registry.h"

namespace uavtb::scenarios {

extern const char* const kDefaultScenarioYaml;

namespace loader_internal {

std::optional<Scenario> Parser::Parse(const Value& root) {
  const std::optional<Map> top = Map::Open(
      root, {"name",     "description", "tags",          "seed",         "seeds",
             "duration", "physics_dt",  "metrics_after", "world",        "vehicle_template",
             "wind",     "navigation",  "environment",   "msaa_samples", "vehicles",
             "actors",   "layout",      "crowd",         "cameras",      "controllers",
             "events",   "expectations", "output"},
      {"name", "duration", "world", "vehicles"});
  if (!top) return std::nullopt;
  ParseRun(*top);
  s_.world_file = ResolveFile(*top, "world", "world", "");
  s_.vehicle_template =
      ResolveFile(*top, "vehicle_template", "vehicle template", kDefaultVehicleTemplate);
  ParseWind(*top);
  if (std::optional<sim::NavigationOptions> nav = ParseNavigation(*top, s_.navigation)) {
    s_.navigation = *nav;
  }
  ReadEnvironment(*top, doc_.failed() ? fs::path() : s_.world_file, s_.environment);
  if (top->Has("msaa_samples")) {
    int samples = 0;
    top->Read("msaa_samples", samples, yaml_reader::Closed(0, 16));
    s_.msaa_samples = samples;
  }
  ForEach(*top, "vehicles", true, &Parser::ParseVehicle);
  ForEach(*top, "actors", false, &Parser::ParseActor);
  ParseLayout(*top);
  ForEach(*top, "cameras", false, &Parser::ParseCamera);
  ForEach(*top, "controllers", false, &Parser::ParseController);
  ForEach(*top, "events", false, &Parser::ParseEvent);
  ForEach(*top, "expectations", false, &Parser::ParseExpectation);
  ParseOutput(top->Get("output"));
  if (doc_.failed()) return std::nullopt;
  return std::move(s_);
}

// name, seeds, times.
void Parser::ParseRun(const Map& m) {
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

// Absolute, else relative to the scenario's folder, else DataRoot()/worlds.
// An absent key means `default_file`.
fs::path Parser::ResolveFile(const Map& m, std::string_view key, const std::string& what,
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
void Parser::ForEach(const Map& m, std::string_view key, bool at_least_one,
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

void Parser::ReadRate(const Map& m, std::string_view key, double& out) {
  m.Read(key, out, kRate);
  const double physics_hz = 1.0 / s_.physics_dt_s;
  if (auto v = m.Get(key); v && !doc_.failed() && out > physics_hz * (1 + 1e-9)) {
    v->Fail(std::string(key) + " " + FormatNumber(out) + " is faster than the physics rate (" +
            FormatNumber(physics_hz) + " Hz, physics_dt " + FormatNumber(s_.physics_dt_s) + ")");
  }
}

// An options struct's own Validate(), reported at its block (or, when the
// block is absent, at the mapping that would hold it).
void Parser::CheckOptions(const Map& parent, std::string_view key, const Status& status) {
  if (doc_.failed() || status.ok()) return;
  if (auto block = parent.Get(key)) {
    block->Fail(status.message());
  } else {
    const Value& at = parent.self();
    doc_.Fail(at.line(), at.path() + "." + std::string(key), status.message());
  }
}

std::string Parser::ReadVehicleRef(const Value& v) {
  std::string name = v.AsString().value_or("");
  if (!doc_.failed() && !FindVehicle(name)) {
    std::vector<std::string> names;
    for (const VehicleConfig& x : s_.vehicles) names.push_back(x.name);
    v.Fail("vehicle '" + name + "' is not defined" + SuggestionSuffix(name, Views(names)));
  }
  return name;
}

// "<vehicle>/<camera>".
std::string Parser::ReadCameraRef(const Value& v) {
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

const VehicleConfig* Parser::FindVehicle(const std::string& name) const {
  for (const VehicleConfig& v : s_.vehicles) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

const CameraConfig* Parser::FindCamera(const std::string& vehicle, const std::string& name) const {
  for (const CameraConfig& c : s_.cameras) {
    if (c.vehicle == vehicle && c.name == name) return &c;
  }
  return nullptr;
}

std::vector<std::string> Parser::CameraNamesOn(const std::string& vehicle) const {
  std::vector<std::string> names;
  for (const CameraConfig& c : s_.cameras) {
    if (c.vehicle == vehicle) names.push_back(c.name);
  }
  return names;
}

const ControllerConfig* Parser::FindController(const std::string& vehicle) const {
  for (const ControllerConfig& c : s_.controllers) {
    if (c.vehicle == vehicle) return &c;
  }
  return nullptr;
}

}  // namespace loader_internal

namespace {

using loader_internal::Document;
using loader_internal::Parser;
using loader_internal::Value;
namespace fs = std::filesystem;

constexpr char kDefaultSourceName[] = "<default:scenarios/leader_follower.yaml>";

Status Error(const std::string& file, int line, const std::string& what) {
  return Status::Error(InputErrorMessage(file, line, "", what));
}

}  // namespace

const std::vector<std::string>& KnownMetrics() {
  static const std::vector<std::string> kMetrics = {
      "formation_error_rms",   "formation_error_max",   "longest_lost_s",
      "time_lost_s",           "time_tracked_fraction", "range_error_rms",
      "bearing_error_rms_deg", "final_formation_error", "turn_detection_delay_s",
      "landing_success",       "touchdown_clearance_m", "time_to_decision_s",
      "time_to_touchdown_s",   "landing_aborts",        "landing_forced",
      "closest_person_m",      "hover_parallax_px"};
  return kMetrics;
}

fs::path DataRoot() {
  if (const char* dir = std::getenv("UAVTB_DATA_DIR"); dir != nullptr && *dir != '\0') {
    return fs::path(dir);
  }
  return fs::path(UAVTB_SOURCE_DIR);
}

StatusOr<Scenario> LoadScenarioText(const std::string& yaml, const std::string& source_name,
                                    const fs::path& base_dir,
                                    const std::vector<ScenarioOverride>& overrides) {
  StatusOr<YAML::Node> parsed = yaml_reader::ParseMappingDocument(yaml, source_name);
  if (!parsed.ok()) return parsed.status();
  YAML::Node& root = parsed.value();
  for (const ScenarioOverride& o : overrides) {
    if (Status st = ApplyOverride(root, o); !st.ok()) return st;
  }
  Document doc(source_name);
  std::error_code ec;
  fs::path base = fs::absolute(base_dir.empty() ? fs::path(".") : base_dir, ec).lexically_normal();
  std::optional<Scenario> s;
  try {
    s = Parser(doc, base).Parse(Value(doc, root, "", root.Mark().line + 1));
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (!s) {
    if (overrides.empty()) return doc.status();
    return Status::Error(doc.status().message() + " (with " + DescribeOverrides(overrides) + ")");
  }
  s->source = source_name;
  return std::move(*s);
}

StatusOr<Scenario> LoadScenarioFile(const fs::path& path,
                                    const std::vector<ScenarioOverride>& overrides) {
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error(name, 0, "scenario file not found");
  if (!fs::is_regular_file(path, ec)) return Error(name, 0, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) return Error(name, 0, "cannot read the scenario file");
  StatusOr<Scenario> s = LoadScenarioText(text.str(), name, path.parent_path(), overrides);
  if (s.ok()) s->source = path;
  return s;
}

const std::string& DefaultScenarioText() {
  static const std::string kText(kDefaultScenarioYaml);
  return kText;
}

StatusOr<Scenario> LoadDefaultScenario(const std::vector<ScenarioOverride>& overrides) {
  return LoadScenarioText(DefaultScenarioText(), kDefaultSourceName, DataRoot() / "scenarios",
                          overrides);
}

}  // namespace uavtb::scenarios
