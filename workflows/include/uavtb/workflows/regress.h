// Scenario regression (`uavtb regress`, docs/regress.md): every scenario file
// under some paths, once per seed of its `seeds` list (else its `seed`), each
// run in its own `uavtb run` process, several at a time. A sweep spec among
// the files (sweep.h) is a family of runs: each grid point, variant and seed
// is one, named <spec>/<variant>/p<k> and judged by the spec's metric bounds
// instead of the scenario's expectations. Each run's verdict
// comes from its expectations and, with a baseline, from the stored metrics
// within per-metric tolerances. Writes junit.xml, summary.txt and report.html
// into the output folder; the runs' own outputs go to <out>/<scenario>/seed<k>/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows {

struct RegressOptions {
  std::vector<std::filesystem::path> paths;  // files or folders (searched for *.yaml)
  std::filesystem::path out_dir = "out/regress";
  std::filesystem::path uavtb;                    // the uavtb executable that runs each scenario
  int jobs = 1;                                   // processes at a time
  std::vector<std::string> skip_tags;             // scenarios with any of these tags are skipped
  std::vector<std::string> only_tags;             // if not empty: only scenarios with one of these
  std::optional<std::filesystem::path> baseline;  // folder holding baseline.json
  bool update_baseline = false;                   // write the runs' metrics as the new baseline
  bool video = true;
  bool progress = false;  // one line per finished run on stderr
};

// Tolerance of one metric against the baseline: |value - base| <= abs + rel * |base|.
struct Tolerance {
  double abs = 1e-9;
  double rel = 0.05;
};

struct RegressCheck {
  std::string metric;
  std::string kind;                // "expectation" | "baseline"
  std::optional<double> min, max;  // the bound (baseline: base -/+ tolerance)
  double value = 0;
  bool pass = true;
};

struct RegressRun {
  std::string scenario;  // its `name`
  std::filesystem::path file;
  std::uint64_t seed = 0;
  // A sweep spec's point: the keys it sets ("key=value", as --set takes them).
  std::vector<std::string> set;
  std::filesystem::path dir;  // its outputs
  int exit_code = -1;         // of `uavtb run`
  double wall_s = 0;
  std::map<std::string, double> metrics;
  std::vector<RegressCheck> checks;
  std::string error;  // why it did not produce a report (internal error, crash)
  bool pass = false;
};

struct RegressResult {
  std::vector<RegressRun> runs;
  int skipped = 0;  // scenarios left out by tag
  bool all_pass = false;
};

// Finds and validates the scenarios (bad input: one message, nothing run),
// runs them and writes the reports. Exit code for the command: 0 when every
// run passes, 1 when one fails.
StatusOr<RegressResult> Regress(const RegressOptions& options);

// The table printed on stdout (also summary.txt): one line per run.
std::string RegressSummary(const RegressResult& result);

}  // namespace uavtb::workflows
