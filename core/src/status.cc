#include "uavtb/core/status.h"

#include <cstdio>

namespace uavtb {

std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string InputErrorMessage(const std::string& file, int line, const std::string& key,
                              const std::string& what) {
  std::string out = file;
  // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on
  // "literal" + std::string temporaries here.
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  out += ": ";
  if (!key.empty()) {
    out += "key '";
    out += key;
    out += "': ";
  }
  out += what;
  return out;
}

}  // namespace uavtb
