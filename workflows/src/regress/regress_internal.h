// The parts of `uavtb regress` (regress.h): the run of every job
// (regress.cc), the baseline (baseline.cc) and the reports (reports.cc).
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/workflows/regress.h"

namespace uavtb::workflows::regress_internal {

using Json = nlohmann::ordered_json;

// "<scenario>/seed<seed>": a run's key in the baseline.
inline std::string RunKey(const std::string& scenario, std::uint64_t seed) {
  return scenario + "/seed" + std::to_string(seed);
}

// A report's number (null: no samples, NaN).
double JsonNumber(const Json& v);
std::string ReadText(const std::filesystem::path& p);

struct Baseline {
  std::map<std::string, Tolerance> tolerances;  // "default" and per metric
  Json runs = Json::object();
};
// DIR/baseline.json (empty when absent and !must_exist).
StatusOr<Baseline> LoadBaseline(const std::filesystem::path& dir, bool must_exist);
// Adds the baseline's checks of `run`'s metrics to run.checks.
void CompareWithBaseline(const Baseline& b, RegressRun& run);
// The baseline with `runs`' metrics in place of the old ones.
Status WriteBaseline(const std::filesystem::path& dir, const Baseline& old,
                     const std::vector<RegressRun>& runs);

// "PASS", "FAIL", "ERROR".
std::string Verdict(const RegressRun& run);
std::string JunitXml(const RegressResult& r, double wall_s);
std::string Summary(const RegressResult& r);
std::string Html(const RegressResult& r, const std::filesystem::path& out_dir);

}  // namespace uavtb::workflows::regress_internal
