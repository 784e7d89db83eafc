#include "report_json.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace uavtb::scenarios {
namespace {

using Json = nlohmann::ordered_json;

Json Bound(const std::optional<double>& b) { return b ? Json(*b) : Json(nullptr); }

}  // namespace

std::string ReportJson(const Scenario& s, const RunState& run, const RunResult& r) {
  Json j;
  j["scenario"] = s.name;
  // The file name only, so the report does not depend on where the repo lives.
  const std::string source = s.source.string();
  j["source"] = source.starts_with("<") ? source : s.source.filename().string();
  j["seed"] = r.seed;
  j["duration_s"] = s.duration_s;
  j["physics_dt_s"] = s.physics_dt_s;
  j["metrics_after_s"] = s.metrics_after_s;
  j["result"] = r.passed ? "pass" : "fail";
  Json metrics = Json::object();
  for (const auto& m : r.metrics) metrics[m.name] = m.value;
  j["metrics"] = metrics;
  Json ex = Json::array();
  for (const auto& e : r.expectations) {
    ex.push_back({{"metric", e.metric},
                  {"min", Bound(e.min)},
                  {"max", Bound(e.max)},
                  {"value", e.value},
                  {"verdict", e.pass ? "pass" : "fail"}});
  }
  j["expectations"] = ex;
  Json cams = Json::array();
  for (const auto& c : run.cameras) {
    Json cj;
    cj["camera"] = c.full_name;
    cj["rate_hz"] = 1e6 / static_cast<double>(c.period);
    cj["size"] = {c.config->mount.width, c.config->mount.height};
    cj["frames"] = c.frames;
    cj["frames_dropped"] = c.frames_dropped;
    if (c.has_pipeline) {
      cj["pipeline"] = c.config->perception->pipeline;
      if (!c.latency_model.empty()) {
        // A latency model (latency: dm642_model): the model's time per
        // processed frame, the rate the processor keeps up with, and the
        // frames it dropped.
        std::vector<double> ms = c.modelled_ms;
        std::sort(ms.begin(), ms.end());
        const double median = ms.empty() ? 0.0 : ms[ms.size() / 2];
        const double duration = c.period * 1e-6 * c.frames;
        cj["perception_latency_model"] = c.latency_model;
        cj["perception_latency_ms"] = median;
        cj[c.latency_model + "_ms"] = {{"median", median},
                                       {"min", ms.empty() ? 0.0 : ms.front()},
                                       {"max", ms.empty() ? 0.0 : ms.back()}};
        cj[c.latency_model + "_capacity_fps"] = median > 0 ? 1e3 / median : 0.0;
        cj["frames_dropped_busy"] = c.frames_busy;
        cj["frames_processed"] = static_cast<long>(ms.size());
        cj["processed_fps"] = duration > 0 ? static_cast<double>(ms.size()) / duration : 0.0;
      } else {
        cj["perception_latency_ms"] = static_cast<double>(c.fixed_latency) / 1e3;
      }
      cj["arithmetic"] = c.config->perception->pipeline == "leader_moments"
                             ? c.config->perception->leader_moments.arithmetic
                             : "float";
      cj["frames_with_detection"] = c.frames_with_detection;
      cj["frames_target_visible"] = c.frames_target_visible;
    }
    cams.push_back(cj);
  }
  j["cameras"] = cams;
  Json ctls = Json::array();
  for (const auto& c : run.controllers) {
    ctls.push_back({{"vehicle", c.config->vehicle},
                    {"type", c.config->type},
                    {"rate_hz", 1e6 / static_cast<double>(c.period)}});
  }
  j["controllers"] = ctls;
  j["notes"] = r.notes;
  j["timing_file"] = "timing.json";
  return j.dump(2) + "\n";
}

std::string TimingJson(const Scenario& s, const RunResult& r) {
  Json j;
  j["scenario"] = s.name;
  j["seed"] = r.seed;
  j["wall_s"] = r.wall_s;
  j["sim_s"] = s.duration_s;
  j["real_time_factor"] = r.real_time_factor;
  Json stages = Json::array();
  for (const auto& t : r.timings) {
    stages.push_back({{"stage", t.stage},
                      {"calls", t.calls},
                      {"total_ms", t.total_ms},
                      {"mean_ms", t.mean_ms},
                      {"median_ms", t.median_ms}});
  }
  j["stages"] = stages;
  return j.dump(2) + "\n";
}

}  // namespace uavtb::scenarios
