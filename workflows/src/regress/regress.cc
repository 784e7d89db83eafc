#include "uavtb/workflows/regress.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include "regress/regress_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/workflows/process_pool.h"
#include "uavtb/workflows/run_child.h"
#include "uavtb/workflows/sweep.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using namespace regress_internal;  // NOLINT: the parts of this one command

struct Job {
  std::string scenario;
  fs::path file;
  std::uint64_t seed = 0;
  // From a sweep spec: the point's keys, and the spec's bounds, which judge
  // the run in place of the scenario's own expectations.
  std::vector<std::string> set;
  std::vector<SweepMetric> bounds;
  bool from_sweep = false;
};

// A sweep spec (sweep.h) rather than a scenario: a mapping with `axes`.
bool IsSweepSpec(const fs::path& file) {
  try {
    const YAML::Node n = YAML::LoadFile(file.string());
    return n.IsMap() && n["axes"] && n["scenario"];
  } catch (const YAML::Exception&) {
    return false;  // the scenario loader names what is wrong
  }
}

// One job per grid point, variant and seed: "<spec>/<variant>/p<k>".
void AddSweepJobs(const SweepSpec& spec, std::vector<Job>* jobs) {
  const std::vector<SweepPoint> grid = SweepGrid(spec);
  for (size_t p = 0; p < grid.size(); ++p) {
    for (size_t v = 0; v < spec.variants.size(); ++v) {
      char point[32];
      std::snprintf(point, sizeof point, "p%04zu", p);
      std::vector<std::string> set;
      for (const scenarios::ScenarioOverride& o :
           SweepPointOverrides(spec, static_cast<int>(v), grid[p])) {
        set.push_back(o.key + "=" + o.value);
      }
      for (const std::uint64_t seed : spec.seeds) {
        Job job;
        job.scenario = spec.name + "/" + spec.variants[v].name + "/" + point;
        job.file = spec.variants[v].scenario;
        job.seed = seed;
        job.set = set;
        job.from_sweep = true;
        for (const SweepMetric& m : spec.metrics) {
          if (m.bounded()) job.bounds.push_back(m);
        }
        jobs->push_back(std::move(job));
      }
    }
  }
}

bool HasAny(const std::vector<std::string>& tags, const std::vector<std::string>& wanted) {
  return std::any_of(tags.begin(), tags.end(), [&](const std::string& t) {
    return std::find(wanted.begin(), wanted.end(), t) != wanted.end();
  });
}

// Scenario files under the paths, sorted, each validated.
StatusOr<std::vector<Job>> FindJobs(const RegressOptions& o, int* skipped) {
  std::vector<fs::path> files;
  for (const fs::path& p : o.paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::recursive_directory_iterator(p, ec)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") found.push_back(e.path());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      return Status::Error(p.string() + ": no such file or folder");
    }
  }
  if (files.empty()) return Status::Error("no scenario files (*.yaml) under the given paths");
  std::vector<Job> jobs;
  std::map<std::string, fs::path> names;
  // Two files of one name would write into one output folder.
  const auto claim = [&](const std::string& name, const fs::path& f, const char* what) {
    const auto [it, fresh] = names.emplace(name, f);
    return fresh ? Status::Ok()
                 : Status::Error(f.string() + ": " + what + " '" + name + "' is also used by " +
                                 it->second.string() + " (their outputs would collide)");
  };
  const auto selected = [&](const std::vector<std::string>& tags) {
    return !HasAny(tags, o.skip_tags) && (o.only_tags.empty() || HasAny(tags, o.only_tags));
  };
  for (const fs::path& f : files) {
    if (IsSweepSpec(f)) {
      StatusOr<SweepSpec> spec = LoadSweepSpec(f);
      if (!spec.ok()) return spec.status();
      if (Status st = claim(spec->name, f, "name"); !st.ok()) return st;
      if (!selected(spec->tags)) {
        ++*skipped;
        continue;
      }
      AddSweepJobs(*spec, &jobs);
      continue;
    }
    StatusOr<Scenario> s = LoadScenarioFile(f);
    if (!s.ok()) return s.status();
    if (Status st = claim(s->name, f, "scenario name"); !st.ok()) return st;
    if (!selected(s->tags)) {
      ++*skipped;
      continue;
    }
    const std::vector<std::uint64_t> seeds =
        s->seeds.empty() ? std::vector<std::uint64_t>{s->seed} : s->seeds;
    for (const std::uint64_t seed : seeds) {
      Job job;
      job.scenario = s->name;
      job.file = f;
      job.seed = seed;
      jobs.push_back(std::move(job));
    }
  }
  return jobs;
}

// Metrics and expectation checks from a finished run's report.json (a
// sweep point's: its spec's bounds instead of the scenario's expectations).
// `how`: how the child ended (ChildExit::Describe).
void ReadReport(RegressRun& run, const Job& job, const std::string& how) {
  const fs::path report = run.dir / "report.json";
  if (run.exit_code != 0 && run.exit_code != 1) {
    run.error = "uavtb run ended with " + how + ": " + LastLines(ReadText(run.dir / "run.log"), 3);
    return;
  }
  Json j;
  try {
    j = Json::parse(ReadText(report));
  } catch (const Json::exception& e) {
    run.error = "unreadable " + report.string() + ": " + e.what();
    return;
  }
  for (const auto& [name, value] : j["metrics"].items()) run.metrics[name] = JsonNumber(value);
  if (job.from_sweep) {
    for (const SweepMetric& m : job.bounds) {
      RegressCheck c;
      c.metric = m.metric;
      c.kind = "expectation";
      c.min = m.min;
      c.max = m.max;
      const auto it = run.metrics.find(m.metric);
      c.value = it == run.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
      c.pass = m.Passes(c.value);
      run.checks.push_back(c);
    }
    return;
  }
  for (const auto& e : j["expectations"]) {
    RegressCheck c;
    c.metric = e["metric"].get<std::string>();
    c.kind = "expectation";
    if (e["min"].is_number()) c.min = e["min"].get<double>();
    if (e["max"].is_number()) c.max = e["max"].get<double>();
    c.value = JsonNumber(e["value"]);
    c.pass = e["verdict"] == "pass";
    run.checks.push_back(c);
  }
}

}  // namespace

StatusOr<RegressResult> Regress(const RegressOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.jobs < 1) return Status::Error("-j must be >= 1");
  RegressResult result;
  StatusOr<std::vector<Job>> jobs = FindJobs(o, &result.skipped);
  if (!jobs.ok()) return jobs.status();
  std::optional<Baseline> baseline;
  if (o.baseline) {
    auto b = LoadBaseline(*o.baseline, !o.update_baseline);
    if (!b.ok()) return b.status();
    baseline = std::move(b).value();
  }

  result.runs.resize(jobs->size());
  std::vector<std::chrono::steady_clock::time_point> started(jobs->size());
  size_t done = 0;
  for (size_t i = 0; i < jobs->size(); ++i) {
    const Job& job = (*jobs)[i];
    RegressRun& run = result.runs[i];
    run.scenario = job.scenario;
    run.file = job.file;
    run.seed = job.seed;
    run.set = job.set;
    run.dir = o.out_dir / job.scenario / ("seed" + std::to_string(job.seed));
  }
  ProcessPoolCallbacks cb;
  cb.on_start = [&](int task) { started[task] = std::chrono::steady_clock::now(); };
  cb.child = [&](int task, int) {
    const Job& job = (*jobs)[task];
    std::vector<std::string> args;
    if (!o.video) args.push_back("--no-video");
    for (const std::string& kv : job.set) {
      args.push_back("--set");
      args.push_back(kv);
    }
    return ExecUavtbRun(o.uavtb, job.file, job.seed, result.runs[task].dir, args);
  };
  cb.on_exit = [&](const ChildExit& e) {
    RegressRun& run = result.runs[e.task];
    run.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started[e.task]).count();
    run.exit_code = e.exit_code;
    ++done;
    ReadReport(run, (*jobs)[e.task], e.Describe());
    if (baseline && !o.update_baseline && run.error.empty()) CompareWithBaseline(*baseline, run);
    run.pass = run.error.empty() && std::all_of(run.checks.begin(), run.checks.end(),
                                                [](const RegressCheck& c) { return c.pass; });
    if (o.progress) {
      std::fprintf(stderr, "[%zu/%zu] %s seed %llu: %s (%.1f s)\n", done, jobs->size(),
                   run.scenario.c_str(), static_cast<unsigned long long>(run.seed),
                   Verdict(run).c_str(), run.wall_s);
    }
    return true;
  };
  if (Status st = RunInProcesses(static_cast<int>(jobs->size()), o.jobs, cb); !st.ok()) return st;
  result.all_pass = std::all_of(result.runs.begin(), result.runs.end(),
                                [](const RegressRun& r) { return r.pass; });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (Status st = WriteFileAtomic(o.out_dir / "junit.xml", JunitXml(result, wall_s)); !st.ok()) {
    return st;
  }
  if (Status st = WriteFileAtomic(o.out_dir / "summary.txt", Summary(result)); !st.ok()) return st;
  if (Status st = WriteFileAtomic(o.out_dir / "report.html", Html(result, o.out_dir)); !st.ok()) {
    return st;
  }
  if (baseline && o.update_baseline) {
    if (Status st = WriteBaseline(*o.baseline, *baseline, result.runs); !st.ok()) return st;
  }
  return result;
}

std::string RegressSummary(const RegressResult& r) { return Summary(r); }

}  // namespace uavtb::workflows
