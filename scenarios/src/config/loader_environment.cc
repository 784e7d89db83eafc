#include "loader_environment.h"

#include <string>

namespace uavtb::scenarios {

using yaml_reader::Map;
using yaml_reader::Value;

void ReadEnvironment(const Map& parent, const std::filesystem::path& world_file,
                     sim::EnvironmentOptions& out) {
  const std::optional<Value> block = parent.Get("environment");
  if (!block) return;
  const std::optional<Map> m =
      Map::Open(*block, {"time_of_day_h", "latitude_deg", "sun_elevation_deg", "sun_azimuth_deg",
                         "sun_intensity", "ambient", "ground", "ground_material", "ground_tint"});
  if (!m) return;
  const auto optional_number = [&](std::string_view key, std::optional<double>& field,
                                   const yaml_reader::Range& range) {
    if (!m->Has(key)) return;
    double v = 0;
    m->Read(key, v, range);
    field = v;
  };
  optional_number("time_of_day_h", out.time_of_day_h, yaml_reader::Closed(0, 24));
  m->Read("latitude_deg", out.latitude_deg, yaml_reader::Closed(-89, 89));
  optional_number("sun_elevation_deg", out.sun_elevation_deg, yaml_reader::Closed(1, 90));
  optional_number("sun_azimuth_deg", out.sun_azimuth_deg, yaml_reader::Closed(-360, 360));
  m->Read("sun_intensity", out.sun_intensity, yaml_reader::Closed(0, 3));
  m->Read("ambient", out.ambient, yaml_reader::Closed(0, 3));
  m->Read("ground", out.ground);
  m->Read("ground_material", out.ground_material);
  m->Read("ground_tint", out.ground_tint, yaml_reader::Closed(0, 3));
  if (block->failed()) return;
  // The messages of sim's checks start with the key they concern.
  const auto report = [&](const Status& s) {
    if (s.ok()) return;
    const std::string key = s.message().substr(0, s.message().find(':'));
    if (const std::optional<Value> at = m->Get(key); at && key.size() + 2 <= s.message().size()) {
      at->Fail(s.message().substr(key.size() + 2));
    } else {
      block->Fail(s.message());
    }
  };
  report(out.Validate());
  if (!block->failed() && !world_file.empty()) {
    report(sim::CheckEnvironmentForWorld(out, world_file));
  }
}

}  // namespace uavtb::scenarios
