// The scenario parser, private to the loader. One Parser reads one document;
// its sections are parsed in a fixed order (top level, files, vehicles,
// actors, cameras, controllers, events, expectations, output) so a reference
// can only name something already validated, and the first problem found is
// the one reported. Definitions: loader.cc (top level, vehicles, actors and
// the shared checks), loader_cameras.cc (cameras, perception, infrared,
// injectors), loader_controllers.cc (controllers, events, expectations,
// output).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uavtb/scenarios/config/option_fields.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios::loader_internal {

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
using namespace option_fields;  // NOLINT: the tables and ranges read as a schema

inline constexpr char kDefaultVehicleTemplate[] = "quadrotor.xml";
// 32 degrees horizontal on a 640 x 512 sensor: 2 atan(tan(16 deg) * 512 / 640).
inline constexpr double kIrDefaultFovyDeg = 25.8398;

inline Keys Views(const std::vector<std::string>& names) {
  return Keys(names.begin(), names.end());
}

inline std::string LineRef(int line) { return "line " + std::to_string(line); }

class Parser {
 public:
  Parser(Document& doc, fs::path base_dir) : doc_(doc), base_dir_(std::move(base_dir)) {}

  std::optional<Scenario> Parse(const Value& root);

 private:
  // name, seeds, times.
  void ParseRun(const Map& m);

  // `wind: calm` turns the wind off; a mapping overrides sim::WindOptions.
  void ParseWind(const Map& top);

  // Absolute, else relative to the scenario's folder, else DataRoot()/worlds.
  // An absent key means `default_file`.
  fs::path ResolveFile(const Map& m, std::string_view key, const std::string& what,
                       const std::string& default_file);

  // Parses every item of list `key` with `parse`; `at_least_one` for required lists.
  void ForEach(const Map& m, std::string_view key, bool at_least_one,
               void (Parser::*parse)(const Value&));

  static std::vector<sim::Waypoint> ParsePath(const Value& list);

  void ParseVehicle(const Value& item);

  void ParseActor(const Value& item);
  void ParseLayout(const Map& top);

  void ParseCamera(const Value& item);

  PerceptionConfig ParsePerception(const Value& block, const CameraConfig& camera);

  void ParseController(const Value& item);

  // The camera (required unless the controller follows the radio alone)
  // and the leader it follows (the camera's target; required without one).
  bool ParseControllerLeader(const Map& m, ControllerConfig& c);
  void ParseLandingController(const Map& m, const Value& item, ControllerConfig& c);

  void ParseEvent(const Value& item);

  void ParseExpectation(const Value& item);

  void ParseOutput(const std::optional<Value>& block);

  // A rate in (0, 1000] Hz that the physics step can sample.
  void ReadRate(const Map& m, std::string_view key, double& out);

  // An options struct's own Validate(), reported at its block (or, when the
  // block is absent, at the mapping that would hold it).
  void CheckOptions(const Map& parent, std::string_view key, const Status& status);
  std::optional<sim::NavigationOptions> ParseNavigation(const Map& parent,
                                                        const sim::NavigationOptions& base);

  render::IrOptions ParseIr(const Map& camera);

  static std::optional<Map> ReadFieldsWithAgc(const Map& camera, render::IrOptions& o);

  // An occlusion target is a vehicle or actor the camera can see (not its carrier).
  void CheckOcclusionTarget(const Value& item, const InjectorConfig& inj, const CameraConfig& c);

  std::string ReadVehicleRef(const Value& v);

  // "<vehicle>/<camera>".
  std::string ReadCameraRef(const Value& v);

  const VehicleConfig* FindVehicle(const std::string& name) const;
  const CameraConfig* FindCamera(const std::string& vehicle, const std::string& name) const;
  std::vector<std::string> CameraNamesOn(const std::string& vehicle) const;
  const ControllerConfig* FindController(const std::string& vehicle) const;

  Document& doc_;
  fs::path base_dir_;
  Scenario s_;
};

}  // namespace uavtb::scenarios::loader_internal
