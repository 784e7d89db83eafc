// How `uavtb tune` runs a batch of closed-loop runs: each in a forked local
// process, or all through an external batch command (TuneOptions::
// batch_command; the file format is described in tune.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows::tune_batch {

// A finished run's report metrics by name (NaN: a metric without samples);
// empty: the run failed.
using RunMetrics = std::map<std::string, double>;

// Runs every scenario with its seed in a forked process of its own, `jobs`
// at a time. Errors (internal): a run that failed or died, named by its seed.
StatusOr<std::vector<RunMetrics>> RunForked(const std::vector<Scenario>& scenarios,
                                            const std::vector<std::uint64_t>& seeds, int jobs);

// One line of a batch file.
struct BatchRun {
  int run = 0;                                        // over the whole tune, from 0
  std::vector<std::pair<std::string, double>> gains;  // name, value
  std::uint64_t seed = 0;
  std::filesystem::path out_dir;  // absolute: the worker writes report.json there
};

struct BatchCommand {
  std::string command;          // a shell command; the batch file is appended as its last argument
  std::filesystem::path file;   // the batch file to write
  std::filesystem::path uavtb;  // exported as UAVTB
  std::filesystem::path spec;   // exported as UAVTB_TUNE_SPEC
};

// Writes `runs` into the batch file (clearing each run's folder), runs the
// command and waits for it, then reads every run's report.json. A failed
// command, or a run without a readable report of its seed, is an internal
// error naming the runs.
StatusOr<std::vector<RunMetrics>> RunThroughCommand(const BatchCommand& batch,
                                                    const std::vector<BatchRun>& runs);

// Line `task` (from 0) of a batch file.
StatusOr<BatchRun> ReadBatchLine(const std::filesystem::path& file, int task);

}  // namespace uavtb::workflows::tune_batch
