#include "uavtb/core/status.h"

namespace uavtb {

std::string InputErrorMessage(const std::string& file, int line, const std::string& key,
                              const std::string& what) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += "key '" + key + "': ";
  out += what;
  return out;
}

}  // namespace uavtb
