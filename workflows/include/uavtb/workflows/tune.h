// Gain tuning (`uavtb tune TUNE.yaml`, docs/tune.md): closed-loop runs of a
// scenario, perception in the loop, scored by a weighted sum of report
// metrics averaged over a seed list, searched by grid, random sampling or an
// NLopt derivative-free optimiser. Each run is a forked process of its own
// (runs are independent and reproducible); several run at a time, or a
// batch command runs them elsewhere (a Slurm job array: docs/cluster.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows {

struct TuneGain {
  std::string name;  // a formation `gains` or `limits` key (docs/scenarios.md), e.g. "kp"
  double lo = 0, hi = 0;
  int line = 0;
};

struct TuneSpec {
  std::filesystem::path source;
  std::filesystem::path scenario_file;
  Scenario scenario;
  std::vector<std::uint64_t> seeds = {1};     // averaged for the cost
  std::vector<std::uint64_t> held_out_seeds;  // best vs the scenario's own gains, at the end
  std::vector<TuneGain> gains;
  std::vector<std::pair<std::string, double>> cost;  // metric, weight
  std::string method =
      "bobyqa";            // grid | random | bobyqa | cobyla | neldermead | sbplx | crs2 | isres
  int budget = 20;         // evaluations (grid: at most this many points)
  int grid_points = 3;     // per gain, for grid
  std::uint64_t seed = 1;  // random sampling and stochastic optimisers
};

StatusOr<TuneSpec> LoadTuneSpec(const std::filesystem::path& path);

// Batch command (`uavtb tune --batch-command CMD`): the runs of each batch
// (grid and random: every point at once; the optimisers: one evaluation's
// seeds; then the held-out seeds) are not forked here but handed to CMD:
//
//   1. the driver writes <out>/batches/batch-NNNN.jsonl, one JSON object a
//      line, e.g.
//        {"run":7,"gains":{"kp":0.3,"kff":0.5},"seed":2,"out":"/abs/<out>/runs/run-000007"}
//      (`run` counts over the whole tune; `out` is cleared first);
//   2. it runs `/bin/sh -c 'CMD <batch file>'` with UAVTB (the uavtb
//      executable) and UAVTB_TUNE_SPEC (the tune spec, absolute) in the
//      environment and waits for it. CMD must run, for every line K from 0,
//        $UAVTB tune-worker $UAVTB_TUNE_SPEC --batch <batch file> --task K
//      in any order and anywhere that sees the same files, and return when
//      all have finished (deploy/slurm/tune_batch.sh: one array task a line);
//   3. it reads each line's <out>/report.json. A non-zero exit of CMD, or a
//      run without a readable report of its seed, stops the tune with an
//      internal error naming the run (locally a failed run costs 1e9).
// Runs are deterministic, so tune.csv is the one a local run writes.
struct TuneOptions {
  std::filesystem::path out_dir;  // default out/tune/<scenario name>
  int jobs = 1;                   // runs at a time (local runs only)
  bool progress = false;          // a line per evaluation on stderr
  std::string batch_command;      // empty: forked local runs
  std::filesystem::path uavtb;    // the executable the batch command runs (UAVTB)
};

struct TuneEvaluation {
  int index = 0;
  std::vector<double> gains;  // in TuneSpec::gains order
  double cost = 0;
  std::vector<std::vector<double>> metrics;  // [seed][cost metric]
};

struct TuneResult {
  std::vector<TuneEvaluation> evaluations;
  int best = -1;                      // index into evaluations
  std::vector<double> default_gains;  // the scenario's own
  double default_cost = 0;            // over the tuning seeds
  // Over the held-out seeds (when given): the cost metrics' means.
  std::vector<double> held_out_default, held_out_best;
  std::filesystem::path out_dir;
};

StatusOr<TuneResult> Tune(const TuneSpec& spec, const TuneOptions& options);

// `uavtb tune-worker`: runs line `task` (from 0) of a batch file that Tune
// wrote for its batch command: the scenario with that line's gains (they
// must be the spec's) and seed, its outputs (report.json; no video or plots)
// in the line's folder.
StatusOr<RunResult> RunTuneTask(const TuneSpec& spec, const std::filesystem::path& batch_file,
                                int task);

}  // namespace uavtb::workflows
