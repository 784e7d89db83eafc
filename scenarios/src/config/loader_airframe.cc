#include "loader_airframe.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "uavtb/sim/airframes.h"

namespace uavtb::scenarios {

using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::Value;

std::optional<sim::AirframeSkin> ReadAirframeSkin(const Map& parent) {
  const std::optional<Value> block = parent.Get("airframe");
  if (!block) return std::nullopt;
  const std::optional<Map> m = Map::Open(*block, {"class", "size_m"}, {"class"});
  if (!m) return std::nullopt;
  sim::AirframeSkin skin;
  const Value class_key = *m->Get("class");
  skin.class_name = class_key.AsString().value_or("");
  if (block->failed()) return std::nullopt;
  if (sim::FindAirframe(skin.class_name) == nullptr) {
    const std::vector<sim::AirframeClass>& catalogue = sim::AirframeCatalogue();
    Keys names(catalogue.size());
    std::transform(catalogue.begin(), catalogue.end(), names.begin(),
                   [](const sim::AirframeClass& c) { return std::string_view(c.name); });
    class_key.Fail("unknown airframe class '" + skin.class_name + "'" +
                   yaml_reader::SuggestionSuffix(skin.class_name, names));
    return std::nullopt;
  }
  m->Read("size_m", skin.size_m, yaml_reader::AtLeast(0));
  if (block->failed()) return std::nullopt;
  return skin;
}

void ReadPathOrientation(const Map& point, size_t index, sim::ActorSpec& actor) {
  const bool has = point.Has("rpy_deg");
  if (index > 0 && has != !actor.rpy_deg.empty()) {
    const std::string what = "rpy_deg must be given for every path point or for none";
    if (has) {
      point.Get("rpy_deg")->Fail(what + " (the first point has none)");
    } else {
      point.self().Fail(what + " (the first point has one)");
    }
    return;
  }
  if (!has) return;
  Vec3 rpy = Vec3::Zero();
  point.Read("rpy_deg", rpy, yaml_reader::Closed(-360, 360));
  actor.rpy_deg.push_back(rpy);
}

void RejectReservedName(const Value& name, const std::string& value) {
  const std::string reserved = sim::kWorldCameraOwner;
  if (!name.failed() && value == reserved) {
    name.Fail("name '" + reserved + "' is reserved (world cameras are named '" + reserved +
              "/<camera>')");
  }
}

}  // namespace uavtb::scenarios
