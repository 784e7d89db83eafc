// What `uavtb tune` writes: tune.csv, best.yaml, tune.json and the plots.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/output/plot.h"
#include "uavtb/workflows/tune.h"

namespace uavtb::workflows::tune_internal {
namespace {

// The scenario file with the best gains written into every formation controller.
std::string BestScenarioYaml(const TuneSpec& spec, const std::vector<double>& gains) {
  YAML::Node root = YAML::LoadFile(spec.scenario_file.string());
  for (YAML::Node c : root["controllers"]) {
    for (size_t i = 0; i < spec.gains.size(); ++i) {
      // yaml-cpp turns a double into 17 significant digits when it is assigned (0.3 becomes
      // 0.29999999999999999), before any emitter precision applies; write the shortest text that
      // reads back to the same double instead.
      char text[32];
      const auto end = std::to_chars(text, text + sizeof text, gains[i]).ptr;
      c[FindGain(spec.gains[i].name)->block][spec.gains[i].name] = std::string(text, end);
    }
  }
  YAML::Emitter out;
  out << root;
  return "# " + spec.scenario.name + " with the gains found by `uavtb tune " +
         spec.source.filename().string() + "`\n" + out.c_str() + "\n";
}

}  // namespace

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
    const cv::Scalar colours[5] = {
        {40, 160, 40}, {60, 200, 160}, {40, 200, 230}, {30, 140, 240}, {40, 40, 200}};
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

}  // namespace uavtb::workflows::tune_internal
