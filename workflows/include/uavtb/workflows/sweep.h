// `uavtb sweep` (docs/sweep.md): a scenario flown over a grid of values of
// one or more of its keys (an injector's strength, a gain, any key `--set`
// can name), once per seed and per variant (another pipeline, another
// scenario), each run a `uavtb run` child in the process pool. Writes
// sweep.csv (one row per run), one PNG per metric (the metric against the
// first axis' levels: a line per variant at the seeds' median, the seeds'
// range as a band, the bound dashed), sweep.json, an HTML page, and the
// breakdown point of every bounded metric: the first level at which its
// bound fails for the majority of the seeds.
//
// Resumable: a run whose report.json is there, written for the same
// scenario, seed and keys (its run.json), is not run again, so a sweep
// killed at any moment and started again finishes with the same sweep.csv.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/scenarios/config/overrides.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows {

struct SweepMetric {
  std::string metric;
  std::optional<double> min, max;  // the bound; none: plotted, no breakdown
  bool bounded() const { return min || max; }
  bool Passes(double value) const;  // NaN fails a bounded metric
};

struct SweepAxis {
  std::string key;  // a --set key (config/overrides.h)
  // The values, as YAML text; "none" leaves the key as the scenario has it.
  std::vector<std::string> levels;
  std::string label;  // for plots (default: the key)
  int line = 0;
};

struct SweepVariant {
  std::string name;
  std::filesystem::path scenario;                // absolute
  std::vector<scenarios::ScenarioOverride> set;  // the spec's `set`, then the variant's
};

struct SweepSpec {
  std::filesystem::path source;
  std::string name;
  std::vector<std::string> tags;       // e.g. fast: the test suite runs it
  std::vector<SweepVariant> variants;  // at least one
  std::vector<std::uint64_t> seeds;
  std::vector<SweepMetric> metrics;
  std::vector<SweepAxis> axes;  // 1 to 3; the grid is their product, the last axis fastest
  std::string text;             // the spec file (for sweep.json)
};

// Reads and validates a spec: every variant's scenario with every grid
// point's keys must load (a bad axis key or level names the spec file, the
// axis' line and key, and what the scenario loader said). Bad input: one
// message, nothing run.
StatusOr<SweepSpec> LoadSweepSpec(const std::filesystem::path& path);

// One point of the grid: the level index of each axis.
using SweepPoint = std::vector<int>;
// The grid in run order: the first axis slowest.
std::vector<SweepPoint> SweepGrid(const SweepSpec& spec);

// The keys a point sets for a variant, as `--set` takes them: the spec's
// and the variant's `set`, then each axis' level (none: left out).
std::vector<scenarios::ScenarioOverride> SweepPointOverrides(const SweepSpec& spec, int variant,
                                                             const SweepPoint& point);

// The breakdown rule: values[level][seed] of one metric along one axis; the
// first level at which more than half of the seeds fail `metric`'s bound,
// or nullopt when it holds at every level (or is not bounded).
std::optional<int> BreakdownLevel(const SweepMetric& metric,
                                  const std::vector<std::vector<double>>& values);

struct SweepOptions {
  std::filesystem::path out_dir;  // default out/sweep/<name>
  std::filesystem::path uavtb;    // the executable that runs each point
  int jobs = 1;
  bool progress = false;
};

struct SweepRun {
  int variant = 0;
  SweepPoint point;
  std::uint64_t seed = 0;
  std::vector<double> values;  // per spec metric (NaN: missing)
  bool pass = false;           // every bounded metric within its bound
  bool reused = false;         // its report was there from an earlier call
};

struct SweepBreakdown {
  int variant = 0;
  std::string metric;          // "all": the first level where any bounded metric fails
  SweepPoint others;           // the levels of the axes after the first
  std::optional<int> level;    // index into axes[0].levels; none: it held everywhere
  int failing = 0, seeds = 0;  // at that level
};

struct SweepResult {
  std::vector<SweepRun> runs;  // grid order, then variant, then seed
  std::vector<SweepBreakdown> breakdowns;
  std::filesystem::path out_dir;
  int ran = 0, reused = 0;
};

// Runs what is missing and writes the outputs. Errors: a run that failed or
// crashed (internal; the others still ran and their reports stay).
StatusOr<SweepResult> RunSweep(const SweepSpec& spec, const SweepOptions& options);

// The table printed on stdout: the breakdown points.
std::string SweepSummary(const SweepSpec& spec, const SweepResult& result);

}  // namespace uavtb::workflows
