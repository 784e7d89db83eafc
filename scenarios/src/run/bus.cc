#include "uavtb/scenarios/run/bus.h"

#include <set>

namespace uavtb::scenarios {

Status Wiring::Check() const {
  if (!type_error_.empty()) return Status::Internal(type_error_);
  std::map<std::string, std::string> writer;
  for (const auto& d : declarations_) {
    if (d.use != Use::kWrite) continue;
    if (const auto it = writer.find(d.channel); it != writer.end()) {
      return Status::Internal("channel '" + d.channel + "' has two writers: '" + it->second +
                              "' and '" + d.stage + "'");
    }
    writer[d.channel] = d.stage;
  }
  for (const auto& d : declarations_) {
    if (d.use == Use::kRead && writer.count(d.channel) == 0) {
      return Status::Internal("stage '" + d.stage + "' reads channel '" + d.channel +
                              "', which no stage writes");
    }
  }
  return Status::Ok();
}

std::vector<std::string> Wiring::Describe() const {
  std::vector<std::string> out;
  for (const auto& d : declarations_) {
    out.push_back(d.stage + (d.use == Use::kWrite ? " writes " : " reads ") + d.channel +
                  (d.use == Use::kOptionalRead ? " (optional)" : ""));
  }
  return out;
}

}  // namespace uavtb::scenarios
