#include "uavtb/scenarios/output/injection_records.h"

namespace uavtb::scenarios {

nlohmann::ordered_json InjectionRecordsJson(const std::vector<render::InjectionRecord>& records) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& r : records) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& p : r.params) params[p.name] = p.value;
    list.push_back({{"injector", r.injector}, {"params", params}});
  }
  return list;
}

std::string InjectionLine(Tick t, const std::string& camera,
                          const std::vector<render::InjectionRecord>& records) {
  nlohmann::ordered_json line;
  line["t_us"] = t;
  line["camera"] = camera;
  line["injectors"] = InjectionRecordsJson(records);
  return line.dump() + "\n";
}

}  // namespace uavtb::scenarios
