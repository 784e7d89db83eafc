#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "regress/regress_internal.h"
#include "uavtb/core/atomic_file.h"

namespace uavtb::workflows::regress_internal {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double JsonNumber(const Json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

StatusOr<Baseline> LoadBaseline(const fs::path& dir, bool must_exist) {
  Baseline b;
  b.tolerances["default"] = Tolerance{};
  const fs::path file = dir / "baseline.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    if (must_exist)
      return Status::Error(file.string() + ": no baseline (write one with --update-baseline)");
    return b;
  }
  try {
    const Json j = Json::parse(ReadText(file));
    const Json tolerances = j.value("tolerances", Json::object());
    for (const auto& [metric, t] : tolerances.items()) {
      Tolerance tol;
      tol.abs = t.value("abs", tol.abs);
      tol.rel = t.value("rel", tol.rel);
      if (!(tol.abs >= 0) || !(tol.rel >= 0)) {
        return Status::Error(file.string() + ": key 'tolerances." + metric +
                             "': abs and rel must be >= 0");
      }
      b.tolerances[metric] = tol;
    }
    b.runs = j.value("runs", Json::object());
  } catch (const Json::exception& e) {
    return Status::Error(file.string() + ": not a baseline file: " + e.what());
  }
  return b;
}

void CompareWithBaseline(const Baseline& b, RegressRun& run) {
  const std::string key = RunKey(run.scenario, run.seed);
  if (!b.runs.contains(key)) {
    run.checks.push_back({"(baseline)", "baseline", std::nullopt, std::nullopt, 0, false});
    return;
  }
  for (const auto& [metric, base_json] : b.runs[key].items()) {
    const double base = JsonNumber(base_json);
    const auto t =
        b.tolerances.count(metric) ? b.tolerances.at(metric) : b.tolerances.at("default");
    RegressCheck c;
    c.metric = metric;
    c.kind = "baseline";
    const auto it = run.metrics.find(metric);
    c.value = it == run.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
    if (std::isnan(base)) {
      c.pass = std::isnan(c.value);
    } else {
      const double slack = t.abs + t.rel * std::abs(base);
      c.min = base - slack;
      c.max = base + slack;
      c.pass = c.value >= *c.min && c.value <= *c.max;
    }
    run.checks.push_back(c);
  }
}

Status WriteBaseline(const fs::path& dir, const Baseline& old,
                     const std::vector<RegressRun>& runs) {
  Json j;
  Json tol = Json::object();
  for (const auto& [metric, t] : old.tolerances) tol[metric] = {{"abs", t.abs}, {"rel", t.rel}};
  j["tolerances"] = tol;
  Json out = old.runs;
  for (const auto& r : runs) {
    if (!r.error.empty()) continue;
    Json m = Json::object();
    for (const auto& [name, v] : r.metrics) m[name] = std::isnan(v) ? Json(nullptr) : Json(v);
    out[RunKey(r.scenario, r.seed)] = m;
  }
  j["runs"] = out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  return WriteFileAtomic(dir / "baseline.json", j.dump(2) + "\n");
}

}  // namespace uavtb::workflows::regress_internal
