#include "uavtb/workflows/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlopt.hpp>

#include "batch.h"
#include "tune_internal.h"
#include "uavtb/core/rng.h"
#include "uavtb/scenarios/runner.h"

namespace uavtb::workflows {
namespace {

using tune_internal::FindGain;
using tune_internal::kFailedCost;
using tune_internal::WriteOutputs;

namespace fs = std::filesystem;

Scenario WithGains(const TuneSpec& spec, const std::vector<double>& gains) {
  Scenario s = spec.scenario;
  for (auto& c : s.controllers) {
    for (size_t i = 0; i < spec.gains.size(); ++i) {
      c.formation.*(FindGain(spec.gains[i].name)->member) = gains[i];
    }
  }
  return s;
}

std::vector<double> DefaultGains(const TuneSpec& spec) {
  std::vector<double> g;
  const control::FormationOptions& f = spec.scenario.controllers.front().formation;
  for (const auto& gain : spec.gains) g.push_back(f.*(FindGain(gain.name)->member));
  return g;
}

std::string RunFolderName(const char* prefix, int index, int width) {
  char name[32];
  std::snprintf(name, sizeof name, "%s-%0*d", prefix, width, index);
  return name;
}

class Evaluator {
 public:
  Evaluator(const TuneSpec& spec, const TuneOptions& o, TuneResult& r)
      : spec_(spec), options_(o), result_(r) {}

  // Runs, as one batch, every (point, seed) not run yet. Runs are
  // deterministic, so a point already run (an optimiser starting at the
  // scenario's own gains) is not run again.
  Status Prefetch(const std::vector<std::vector<double>>& points,
                  const std::vector<std::uint64_t>& seeds) {
    std::vector<std::pair<std::vector<double>, std::uint64_t>> todo;
    for (const auto& p : points) {
      for (const auto seed : seeds) {
        const auto key = std::make_pair(p, seed);
        if (!rows_.count(key) && std::find(todo.begin(), todo.end(), key) == todo.end()) {
          todo.push_back(key);
        }
      }
    }
    if (todo.empty()) return Status::Ok();
    StatusOr<std::vector<tune_batch::RunMetrics>> metrics = RunAll(todo);
    if (!metrics.ok()) return metrics.status();
    for (size_t i = 0; i < todo.size(); ++i) {
      std::vector<double> row;
      for (const auto& [metric, weight] : spec_.cost) {
        const auto it = metrics.value()[i].find(metric);
        row.push_back(it == metrics.value()[i].end() ? NAN : it->second);
      }
      rows_[todo[i]] = row;
    }
    return Status::Ok();
  }

  // Mean over `seeds` of each cost metric, per seed in *per_seed.
  StatusOr<std::vector<double>> Means(const std::vector<double>& gains,
                                      const std::vector<std::uint64_t>& seeds,
                                      std::vector<std::vector<double>>* per_seed) {
    if (Status st = Prefetch({gains}, seeds); !st.ok()) return st;
    std::vector<double> mean(spec_.cost.size(), 0.0);
    for (const auto seed : seeds) {
      const std::vector<double>& row = rows_.at({gains, seed});
      for (size_t k = 0; k < row.size(); ++k) mean[k] += row[k] / static_cast<double>(seeds.size());
      if (per_seed) per_seed->push_back(row);
    }
    return mean;
  }

  double Cost(const std::vector<double>& means) const {
    double cost = 0;
    for (size_t k = 0; k < spec_.cost.size(); ++k) cost += spec_.cost[k].second * means[k];
    return std::isfinite(cost) ? cost : kFailedCost;
  }

  StatusOr<double> Evaluate(const std::vector<double>& gains) {
    TuneEvaluation e;
    e.index = static_cast<int>(result_.evaluations.size());
    e.gains = gains;
    StatusOr<std::vector<double>> means = Means(gains, spec_.seeds, &e.metrics);
    if (!means.ok()) return means.status();
    e.cost = Cost(means.value());
    if (result_.best < 0 || e.cost < result_.evaluations[result_.best].cost) result_.best = e.index;
    result_.evaluations.push_back(std::move(e));
    const TuneEvaluation& last = result_.evaluations.back();
    if (options_.progress) {
      std::string g;
      for (size_t i = 0; i < gains.size(); ++i) {
        g += " " + spec_.gains[i].name + "=" + FormatNumber(gains[i]);
      }
      std::fprintf(stderr, "[%d/%d]%s  cost %s  (best %s)\n", last.index + 1, spec_.budget,
                   g.c_str(), FormatNumber(last.cost).c_str(),
                   FormatNumber(result_.evaluations[result_.best].cost).c_str());
    }
    return last.cost;
  }

 private:
  // Forked here, or through the batch command (tune.h).
  StatusOr<std::vector<tune_batch::RunMetrics>> RunAll(
      const std::vector<std::pair<std::vector<double>, std::uint64_t>>& todo) {
    if (options_.batch_command.empty()) {
      std::vector<Scenario> scenarios;
      std::vector<std::uint64_t> seeds;
      for (const auto& [gains, seed] : todo) {
        scenarios.push_back(WithGains(spec_, gains));
        seeds.push_back(seed);
      }
      return tune_batch::RunForked(scenarios, seeds, options_.jobs);
    }
    const fs::path out = fs::absolute(result_.out_dir);
    std::vector<tune_batch::BatchRun> runs;
    for (const auto& [gains, seed] : todo) {
      tune_batch::BatchRun r;
      r.run = runs_++;
      for (size_t i = 0; i < gains.size(); ++i) r.gains.emplace_back(spec_.gains[i].name, gains[i]);
      r.seed = seed;
      r.out_dir = out / "runs" / RunFolderName("run", r.run, 6);
      runs.push_back(std::move(r));
    }
    tune_batch::BatchCommand batch;
    batch.command = options_.batch_command;
    const int index = batches_++;
    batch.file = out / "batches" / (RunFolderName("batch", index, 4) + ".jsonl");
    batch.uavtb = options_.uavtb;
    batch.spec = fs::absolute(spec_.source);
    std::error_code ec;
    if (index == 0) {
      // An earlier tune's batches, logs and runs in this folder are not this one's.
      fs::remove_all(out / "batches", ec);
      fs::remove_all(out / "runs", ec);
    }
    fs::create_directories(batch.file.parent_path(), ec);
    if (ec) return Status::Internal("cannot create " + batch.file.parent_path().string());
    return tune_batch::RunThroughCommand(batch, runs);
  }

  const TuneSpec& spec_;
  const TuneOptions& options_;
  TuneResult& result_;
  // The cost metrics of every run so far, by (gains, seed).
  std::map<std::pair<std::vector<double>, std::uint64_t>, std::vector<double>> rows_;
  int runs_ = 0, batches_ = 0;
};

nlopt::algorithm Algorithm(const std::string& method) {
  if (method == "bobyqa") return nlopt::LN_BOBYQA;
  if (method == "cobyla") return nlopt::LN_COBYLA;
  if (method == "neldermead") return nlopt::LN_NELDERMEAD;
  if (method == "sbplx") return nlopt::LN_SBPLX;
  if (method == "crs2") return nlopt::GN_CRS2_LM;
  return nlopt::GN_ISRES;
}

struct ObjectiveData {
  Evaluator* eval = nullptr;
  Status error;  // why the optimiser was stopped
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free methods only
  auto* d = static_cast<ObjectiveData*>(data);
  StatusOr<double> cost = d->eval->Evaluate(std::vector<double>(x, x + n));
  if (!cost.ok()) {
    d->error = cost.status();
    throw nlopt::forced_stop();  // nlopt.hpp turns it into a stop, optimize() rethrows it
  }
  return cost.value();
}

std::vector<std::vector<double>> GridPoints(const TuneSpec& spec) {
  std::vector<std::vector<double>> points = {{}};
  for (const auto& g : spec.gains) {
    std::vector<std::vector<double>> next;
    for (const auto& p : points) {
      for (int k = 0; k < spec.grid_points; ++k) {
        auto q = p;
        q.push_back(spec.grid_points == 1 ? 0.5 * (g.lo + g.hi)
                                          : g.lo + (g.hi - g.lo) * k / (spec.grid_points - 1));
        next.push_back(q);
      }
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace

StatusOr<TuneResult> Tune(const TuneSpec& spec, const TuneOptions& options) {
  TuneResult r;
  r.out_dir =
      options.out_dir.empty() ? fs::path("out") / "tune" / spec.scenario.name : options.out_dir;
  std::error_code ec;
  fs::create_directories(r.out_dir, ec);
  if (ec) return Status::Error("cannot create output folder " + r.out_dir.string());
  if (options.jobs < 1) return Status::Error("-j must be >= 1");

  Evaluator eval(spec, options, r);
  r.default_gains = DefaultGains(spec);
  // Grid and random points are known up front: one batch with the scenario's own gains.
  std::vector<std::vector<double>> points;
  if (spec.method == "grid") {
    points = GridPoints(spec);
  } else if (spec.method == "random") {
    Rng rng(spec.seed, "tune.random");
    for (int i = 0; i < spec.budget; ++i) {
      std::vector<double> p;
      for (const auto& g : spec.gains) p.push_back(rng.Uniform(g.lo, g.hi));
      points.push_back(p);
    }
  }
  points.insert(points.begin(), r.default_gains);
  if (Status st = eval.Prefetch(points, spec.seeds); !st.ok()) return st;
  StatusOr<std::vector<double>> default_means = eval.Means(r.default_gains, spec.seeds, nullptr);
  if (!default_means.ok()) return default_means.status();
  r.default_cost = eval.Cost(default_means.value());

  if (spec.method == "grid" || spec.method == "random") {
    for (size_t i = 1; i < points.size(); ++i) {
      if (StatusOr<double> c = eval.Evaluate(points[i]); !c.ok()) return c.status();
    }
  } else {
    const unsigned n = static_cast<unsigned>(spec.gains.size());
    nlopt::opt opt(Algorithm(spec.method), n);
    std::vector<double> lo, hi, x, step;
    for (size_t i = 0; i < n; ++i) {
      lo.push_back(spec.gains[i].lo);
      hi.push_back(spec.gains[i].hi);
      x.push_back(std::clamp(r.default_gains[i], lo[i], hi[i]));
      step.push_back(0.25 * (hi[i] - lo[i]));
    }
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_initial_step(step);
    opt.set_maxeval(spec.budget);
    ObjectiveData data{&eval, Status::Ok()};
    opt.set_min_objective(&Objective, &data);
    nlopt::srand(spec.seed);  // CRS2 and ISRES draw from NLopt's generator
    double best = 0;
    try {
      opt.optimize(x, best);
    } catch (const std::exception& e) {
      if (!data.error.ok()) return data.error;
      // Budget reached or a roundoff stop: the evaluations so far stand.
      if (r.evaluations.empty()) return Status::Internal(std::string("nlopt: ") + e.what());
    }
  }
  if (r.best < 0) return Status::Internal("no evaluation finished");
  if (!spec.held_out_seeds.empty()) {
    const std::vector<double>& best = r.evaluations[r.best].gains;
    if (Status st = eval.Prefetch({r.default_gains, best}, spec.held_out_seeds); !st.ok())
      return st;
    r.held_out_default = eval.Means(r.default_gains, spec.held_out_seeds, nullptr).value();
    r.held_out_best = eval.Means(best, spec.held_out_seeds, nullptr).value();
  }
  if (Status st = WriteOutputs(spec, r); !st.ok()) return st;
  return r;
}

StatusOr<RunResult> RunTuneTask(const TuneSpec& spec, const fs::path& batch_file, int task) {
  StatusOr<tune_batch::BatchRun> line = tune_batch::ReadBatchLine(batch_file, task);
  if (!line.ok()) return line.status();
  std::vector<double> gains;
  std::string names;
  for (const auto& g : spec.gains) {
    names += (names.empty() ? "" : ", ") + g.name;
    const auto it = std::find_if(line->gains.begin(), line->gains.end(),
                                 [&](const auto& named) { return named.first == g.name; });
    if (it != line->gains.end()) gains.push_back(it->second);
  }
  if (gains.size() != spec.gains.size() || line->gains.size() != spec.gains.size()) {
    return Status::Error(batch_file.string() + ":" + std::to_string(task + 1) +
                         ": the gains are not the spec's (" + names + ")");
  }
  RunOptions o;
  o.out_dir = line->out_dir;
  o.seed = line->seed;
  o.video = false;
  o.plots = false;
  return RunScenario(WithGains(spec, gains), o);
}

}  // namespace uavtb::workflows
