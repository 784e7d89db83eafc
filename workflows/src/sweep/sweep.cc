// Running a sweep (docs/sweep.md): the runs of the grid that are missing,
// in the process pool, then the breakdown points and the outputs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "sweep/sweep_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/output/progress_bar.h"
#include "uavtb/workflows/json_file.h"
#include "uavtb/workflows/process_pool.h"
#include "uavtb/workflows/run_child.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using scenarios::ScenarioOverride;

// Folder names: p0003 for a grid point, seed7 for a seed.
std::string Numbered(const char* prefix, long k, int width) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%0*ld", prefix, width, k);
  return buf;
}

struct Task {
  int variant = 0, point = 0;
  std::uint64_t seed = 0;
  fs::path dir;
  std::vector<ScenarioOverride> set;
};

// What a run was for: a report is reused only when this matches.
Json RunJson(const SweepSpec& spec, const Task& t) {
  Json set = Json::array();
  for (const ScenarioOverride& o : t.set) set.push_back(o.key + "=" + o.value);
  return {{"scenario", spec.variants[t.variant].scenario.string()}, {"seed", t.seed}, {"set", set}};
}

bool Complete(const SweepSpec& spec, const Task& t) {
  std::error_code ec;
  if (!fs::is_regular_file(t.dir / "report.json", ec)) return false;
  StatusOr<Json> run = ReadJsonFile(t.dir / "run.json");
  return run.ok() && run.value() == RunJson(spec, t);
}

std::vector<Task> Tasks(const SweepSpec& spec, const fs::path& out) {
  std::vector<Task> tasks;
  const std::vector<SweepPoint> grid = SweepGrid(spec);
  for (size_t p = 0; p < grid.size(); ++p) {
    for (size_t v = 0; v < spec.variants.size(); ++v) {
      for (const std::uint64_t seed : spec.seeds) {
        Task t;
        t.variant = static_cast<int>(v);
        t.point = static_cast<int>(p);
        t.seed = seed;
        t.dir = out / "runs" / spec.variants[v].name / Numbered("p", static_cast<long>(p), 4) /
                ("seed" + std::to_string(seed));
        t.set = SweepPointOverrides(spec, t.variant, grid[p]);
        tasks.push_back(std::move(t));
      }
    }
  }
  return tasks;
}

// Runs the tasks that are not complete. Errors: the first run that did not
// write a report (its log's last lines).
Status RunMissing(const SweepSpec& spec, const SweepOptions& o, std::vector<Task>& tasks,
                  std::vector<bool>& reused) {
  std::vector<int> todo;
  for (size_t i = 0; i < tasks.size(); ++i) {
    reused[i] = Complete(spec, tasks[i]);
    if (!reused[i]) todo.push_back(static_cast<int>(i));
  }
  scenarios::ProgressBar progress(o.progress, static_cast<double>(todo.size()), "runs");
  std::string failure;
  ProcessPoolCallbacks cb;
  cb.on_start = [&](int k) {
    // A report of another run must not pass for this one's, even if this
    // one is killed before it writes its own.
    const Task& t = tasks[todo[k]];
    std::error_code ec;
    fs::create_directories(t.dir, ec);
    fs::remove(t.dir / "report.json", ec);
    (void)WriteJsonFile(t.dir / "run.json", RunJson(spec, t));
  };
  cb.child = [&](int k, int) {
    const Task& t = tasks[todo[k]];
    std::vector<std::string> args = {"--no-video", "--no-plots"};
    for (const ScenarioOverride& s : t.set) {
      args.push_back("--set");
      args.push_back(s.key + "=" + s.value);
    }
    return ExecUavtbRun(o.uavtb, spec.variants[t.variant].scenario, t.seed, t.dir, args);
  };
  cb.on_exit = [&](const ChildExit& e) {
    progress.Add();
    // 0: the scenario's expectations pass, 1: one fails; either way a report.
    if (e.exit_code != 0 && e.exit_code != 1 && failure.empty()) {
      const Task& t = tasks[todo[e.task]];
      failure = "the run " + t.dir.string() + " ended with " + e.Describe() + ": " +
                LastLines(sweep_internal::ReadText(t.dir / "run.log"), 3);
    }
    return true;
  };
  const Status st = RunInProcesses(static_cast<int>(todo.size()), o.jobs, cb);
  progress.Done();
  if (!st.ok()) return st;
  return failure.empty() ? Status::Ok() : Status::Internal(failure);
}

StatusOr<SweepRun> ReadRun(const SweepSpec& spec, const Task& t) {
  StatusOr<Json> report = ReadJsonFile(t.dir / "report.json");
  if (!report.ok()) return Status::Internal(report.status().message());
  SweepRun r;
  r.variant = t.variant;
  r.point = SweepGrid(spec)[t.point];
  r.seed = t.seed;
  r.pass = true;
  const Json& metrics = report->contains("metrics") ? (*report)["metrics"] : Json::object();
  for (const SweepMetric& m : spec.metrics) {
    const double v = metrics.contains(m.metric) && metrics[m.metric].is_number()
                         ? metrics[m.metric].get<double>()
                         : std::numeric_limits<double>::quiet_NaN();
    r.values.push_back(v);
    r.pass = r.pass && m.Passes(v);
  }
  return r;
}

}  // namespace

StatusOr<SweepResult> RunSweep(const SweepSpec& spec, const SweepOptions& o) {
  if (o.jobs < 1) return Status::Error("-j must be >= 1");
  SweepResult result;
  result.out_dir = o.out_dir.empty() ? fs::path("out") / "sweep" / spec.name : o.out_dir;
  std::error_code ec;
  fs::create_directories(result.out_dir, ec);
  if (ec) return Status::Error("cannot create output folder " + result.out_dir.string());
  std::vector<Task> tasks = Tasks(spec, result.out_dir);
  std::vector<bool> reused(tasks.size(), false);
  if (Status st = RunMissing(spec, o, tasks, reused); !st.ok()) return st;
  for (size_t i = 0; i < tasks.size(); ++i) {
    StatusOr<SweepRun> r = ReadRun(spec, tasks[i]);
    if (!r.ok()) return r.status();
    r->reused = reused[i];
    (reused[i] ? result.reused : result.ran) += 1;
    result.runs.push_back(std::move(r).value());
  }
  result.breakdowns = sweep_internal::Breakdowns(spec, result.runs);
  if (Status st = sweep_internal::WriteOutputs(spec, result); !st.ok()) return st;
  return result;
}

}  // namespace uavtb::workflows
