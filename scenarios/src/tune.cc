#include "uavtb/scenarios/tune.h"

#include <nlopt.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "option_fields.h"
#include "tune_batch.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/core/rng.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/plot.h"
#include "uavtb/scenarios/runner.h"
#include "yaml_reader.h"

namespace uavtb::scenarios {
namespace {

namespace fs = std::filesystem;
using yaml_reader::Document;
using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::Value;

Keys Views(const std::vector<std::string>& names) { return Keys(names.begin(), names.end()); }

const Keys kMethods = {"grid", "random", "bobyqa", "cobyla", "neldermead", "sbplx", "crs2", "isres"};

// The FormationOptions field behind a tunable key, and its YAML block.
struct GainField {
  double control::FormationOptions::*member = nullptr;
  const char* block = nullptr;  // "gains" | "limits"
};

std::optional<GainField> FindGain(std::string_view key) {
  for (const auto& f : option_fields::kGainFields) {
    if (f.key == key) return GainField{std::get<double control::FormationOptions::*>(f.member), "gains"};
  }
  for (const auto& f : option_fields::kLimitFields) {
    if (f.key == key) return GainField{std::get<double control::FormationOptions::*>(f.member), "limits"};
  }
  return std::nullopt;
}

Keys GainKeys() {
  Keys keys;
  for (const auto& f : option_fields::kGainFields) keys.push_back(f.key);
  for (const auto& f : option_fields::kLimitFields) keys.push_back(f.key);
  return keys;
}

std::vector<std::uint64_t> ReadSeeds(const Map& m, std::string_view key) {
  std::vector<std::uint64_t> seeds;
  if (auto list = m.Get(key)) {
    for (const Value& item : list->AsList().value_or(std::vector<Value>{})) {
      if (auto s = item.AsUint64()) seeds.push_back(*s);
    }
    if (seeds.empty() && !list->failed()) list->Fail(std::string(key) + " must list at least one seed");
  }
  return seeds;
}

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

constexpr double kFailedCost = 1e9;  // a run without a report (or a NaN metric)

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

// The scenario file with the best gains written into every formation controller.
std::string BestScenarioYaml(const TuneSpec& spec, const std::vector<double>& gains) {
  YAML::Node root = YAML::LoadFile(spec.scenario_file.string());
  for (YAML::Node c : root["controllers"]) {
    for (size_t i = 0; i < spec.gains.size(); ++i) {
      c[FindGain(spec.gains[i].name)->block][spec.gains[i].name] = gains[i];
    }
  }
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << root;
  return "# " + spec.scenario.name + " with the gains found by `uavtb tune " +
         spec.source.filename().string() + "`\n" + out.c_str() + "\n";
}

Status WriteOutputs(const TuneSpec& spec, const TuneResult& r) {
  std::string csv = "evaluation";
  for (const auto& g : spec.gains) csv += "," + g.name;
  csv += ",seed";
  for (const auto& c : spec.cost) csv += "," + c.first;
  csv += ",cost\n";
  char num[64];
  auto fmt = [&](double v) {
    std::snprintf(num, sizeof num, "%.10g", v);
    return std::string(num);
  };
  for (const auto& e : r.evaluations) {
    for (size_t s = 0; s < e.metrics.size(); ++s) {
      // Appended piecewise: "," + std::string trips GCC 12's -Wrestrict.
      csv += std::to_string(e.index);
      for (const double g : e.gains) csv.append(",").append(fmt(g));
      csv.append(",").append(std::to_string(spec.seeds[s]));
      for (const double m : e.metrics[s]) csv.append(",").append(fmt(m));
      csv.append(",").append(fmt(e.cost)).append("\n");
    }
  }
  if (Status st = WriteFileAtomic(r.out_dir / "tune.csv", csv); !st.ok()) return st;

  const TuneEvaluation& best = r.evaluations[r.best];
  nlohmann::ordered_json j;
  j["scenario"] = spec.scenario.name;
  j["method"] = spec.method;
  j["seeds"] = spec.seeds;
  j["evaluations"] = r.evaluations.size();
  auto gains_json = [&](const std::vector<double>& g) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (size_t i = 0; i < g.size(); ++i) o[spec.gains[i].name] = g[i];
    return o;
  };
  j["best"] = {{"evaluation", best.index}, {"gains", gains_json(best.gains)}, {"cost", best.cost}};
  j["default"] = {{"gains", gains_json(r.default_gains)}, {"cost", r.default_cost}};
  if (!spec.held_out_seeds.empty()) {
    nlohmann::ordered_json h;
    h["seeds"] = spec.held_out_seeds;
    for (size_t k = 0; k < spec.cost.size(); ++k) {
      h["default"][spec.cost[k].first] = r.held_out_default[k];
      h["best"][spec.cost[k].first] = r.held_out_best[k];
    }
    j["held_out"] = h;
  }
  if (Status st = WriteFileAtomic(r.out_dir / "tune.json", j.dump(2) + "\n"); !st.ok()) return st;
  if (Status st = WriteFileAtomic(r.out_dir / "best.yaml", BestScenarioYaml(spec, best.gains));
      !st.ok()) {
    return st;
  }

  PlotSpec cost;
  cost.title = "tune: cost per evaluation (" + spec.method + ")";
  cost.x_label = "evaluation";
  cost.y_label = "cost";
  PlotSeries each, best_so_far;
  each.label = "cost";
  best_so_far.label = "best so far";
  each.points = true;
  best_so_far.color = cv::Scalar(40, 160, 40);
  double running = std::numeric_limits<double>::infinity();
  for (const auto& e : r.evaluations) {
    if (e.cost >= kFailedCost) continue;
    running = std::min(running, e.cost);
    each.x.push_back(e.index);
    each.y.push_back(e.cost);
    best_so_far.x.push_back(e.index);
    best_so_far.y.push_back(running);
  }
  cost.series = {each, best_so_far};
  cost.hlines.push_back({r.default_cost, "scenario's own gains"});
  if (Status st = WritePlotPng(cost, r.out_dir / "cost.png"); !st.ok()) return st;

  if (spec.gains.size() == 2) {
    // Cost landscape: every evaluated point, coloured by cost quintile.
    std::vector<double> costs;
    for (const auto& e : r.evaluations) {
      if (e.cost < kFailedCost) costs.push_back(e.cost);
    }
    std::sort(costs.begin(), costs.end());
    PlotSpec land;
    land.title = "tune: cost landscape";
    land.x_label = spec.gains[0].name;
    land.y_label = spec.gains[1].name;
    const cv::Scalar colours[5] = {{40, 160, 40}, {60, 200, 160}, {40, 200, 230},
                                   {30, 140, 240}, {40, 40, 200}};
    for (int q = 0; q < 5 && !costs.empty(); ++q) {
      const double lo = costs[costs.size() * q / 5];
      const double hi = costs[std::min(costs.size() - 1, costs.size() * (q + 1) / 5)];
      PlotSeries s;
      s.label = "cost ";
      s.label += FormatNumber(lo);
      s.label += " .. ";
      s.label += FormatNumber(hi);
      s.points = true;
      s.color = colours[q];
      for (const auto& e : r.evaluations) {
        const bool in = e.cost >= lo && (q == 4 ? e.cost <= hi : e.cost < hi);
        if (e.cost < kFailedCost && in) {
          s.x.push_back(e.gains[0]);
          s.y.push_back(e.gains[1]);
        }
      }
      if (!s.x.empty()) land.series.push_back(s);
    }
    PlotSeries star;
    star.label = "best";
    star.points = true;
    star.color = cv::Scalar(0, 0, 0);
    star.x = {best.gains[0]};
    star.y = {best.gains[1]};
    land.series.push_back(star);
    if (Status st = WritePlotPng(land, r.out_dir / "landscape.png"); !st.ok()) return st;
  }
  return Status::Ok();
}

}  // namespace

StatusOr<TuneSpec> LoadTuneSpec(const fs::path& path) {
  const std::string name = path.string();
  std::ifstream in(path);
  if (!in) return Status::Error(InputErrorMessage(name, 0, "", "tune spec not found"));
  std::stringstream text;
  text << in.rdbuf();
  StatusOr<YAML::Node> root = yaml_reader::ParseMappingDocument(text.str(), name);
  if (!root.ok()) return root.status();
  Document doc(name);
  TuneSpec spec;
  spec.source = path;
  try {
    const Value top(doc, root.value(), "", root.value().Mark().line + 1);
    const std::optional<Map> m =
        Map::Open(top, {"scenario", "seeds", "held_out_seeds", "gains", "cost", "method", "budget",
                        "grid_points", "seed"},
                  {"scenario", "gains", "cost"});
    if (m) {
      std::string file;
      m->Read("scenario", file);
      spec.scenario_file = path.parent_path() / file;
      if (!doc.failed()) {
        std::error_code ec;
        if (!fs::is_regular_file(spec.scenario_file, ec)) {
          m->Get("scenario")->Fail("scenario file '" + spec.scenario_file.string() + "' not found");
        } else if (auto s = LoadScenarioFile(spec.scenario_file); !s.ok()) {
          return s.status();
        } else {
          spec.scenario = s.value();
          if (spec.scenario.controllers.empty()) {
            m->Get("scenario")->Fail("the scenario has no formation controller to tune");
          }
        }
      }
      if (auto seeds = ReadSeeds(*m, "seeds"); !seeds.empty()) spec.seeds = seeds;
      spec.held_out_seeds = ReadSeeds(*m, "held_out_seeds");
      if (const std::optional<Map> g = Map::Open(*m->Get("gains"), GainKeys())) {
        for (const std::string_view key : GainKeys()) {
          const auto v = g->Get(key);
          if (!v) continue;
          const auto list = v->AsList();
          if (!list) break;
          if (list->size() != 2) {
            v->Fail("a gain is [low, high], got " + std::to_string(list->size()) + " values");
            break;
          }
          TuneGain gain{std::string(key), 0, 0, v->line()};
          gain.lo = (*list)[0].AsNumber().value_or(0);
          gain.hi = (*list)[1].AsNumber().value_or(0);
          if (!doc.failed() && !(gain.hi > gain.lo)) {
            v->Fail("high must be > low, got [" + FormatNumber(gain.lo) + ", " +
                    FormatNumber(gain.hi) + "]");
          }
          spec.gains.push_back(gain);
        }
        if (!doc.failed() && spec.gains.empty()) m->Get("gains")->Fail("name at least one gain");
      }
      if (const std::optional<Map> c = Map::Open(*m->Get("cost"), Views(KnownMetrics()))) {
        for (const std::string& metric : KnownMetrics()) {
          double w = 0;
          if (!c->Has(metric)) continue;
          c->Read(metric, w, yaml_reader::Above(0));
          spec.cost.push_back({metric, w});
        }
        if (!doc.failed() && spec.cost.empty()) m->Get("cost")->Fail("weight at least one metric");
      }
      m->ReadChoice("method", spec.method, kMethods, "tune method");
      m->Read("budget", spec.budget, yaml_reader::Closed(1, 100000));
      m->Read("grid_points", spec.grid_points, yaml_reader::Closed(1, 1000));
      m->Read("seed", spec.seed);
      if (!doc.failed() && spec.method == "grid") {
        double points = 1;
        for (size_t i = 0; i < spec.gains.size(); ++i) points *= spec.grid_points;
        if (points > spec.budget) {
          m->Get("method")->Fail("the grid has " + FormatNumber(points) +
                                 " points, more than the budget (" + std::to_string(spec.budget) +
                                 ")");
        }
      }
    }
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (doc.failed()) return doc.status();
  return spec;
}

StatusOr<TuneResult> Tune(const TuneSpec& spec, const TuneOptions& options) {
  TuneResult r;
  r.out_dir = options.out_dir.empty() ? fs::path("out") / "tune" / spec.scenario.name : options.out_dir;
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
    if (Status st = eval.Prefetch({r.default_gains, best}, spec.held_out_seeds); !st.ok()) return st;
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

}  // namespace uavtb::scenarios
