#include "recorder.h"

#include <cmath>
#include <cstdio>

#include "uavtb/core/atomic_file.h"

namespace uavtb::scenarios {

int Recorder::Column(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> Recorder::Series(const std::string& name) const {
  std::vector<double> out;
  const int c = Column(name);
  if (c < 0) return out;
  out.reserve(rows_.size());
  for (const auto& r : rows_) out.push_back(r[c]);
  return out;
}

std::string Recorder::ToCsv() const {
  std::string out;
  out.reserve(rows_.size() * columns_.size() * 10 + 256);
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (i) out += ',';
    out += columns_[i];
  }
  out += '\n';
  char buf[32];
  for (const auto& r : rows_) {
    for (size_t i = 0; i < r.size(); ++i) {
      if (i) out += ',';
      // 6 decimals: micrometres and microseconds; "-0.000000" is normalised.
      if (std::isnan(r[i])) {  // not available (e.g. before the first estimate)
        out += "nan";
        continue;
      }
      const double v = (std::abs(r[i]) < 5e-7) ? 0.0 : r[i];
      std::snprintf(buf, sizeof buf, "%.6f", v);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

Status Recorder::WriteCsv(const std::filesystem::path& path) const {
  return WriteFileAtomic(path, ToCsv());
}

}  // namespace uavtb::scenarios
