#include "run_plots.h"

#include <algorithm>

#include "uavtb/scenarios/output/plot.h"

namespace uavtb::scenarios {
namespace {

const cv::Scalar kPalette[] = {cv::Scalar(0, 110, 230), cv::Scalar(200, 90, 20),
                               cv::Scalar(60, 160, 60), cv::Scalar(150, 60, 160),
                               cv::Scalar(30, 30, 30)};

// Intervals worth seeing behind a time plot: the settling time the metrics
// exclude, camera blackouts and leader losses.
std::vector<PlotShade> Shades(const Scenario& s) {
  std::vector<PlotShade> out;
  if (s.metrics_after_s > 0)
    out.push_back({0, s.metrics_after_s, cv::Scalar(232, 232, 232), "settling"});
  for (const auto& e : s.events) {
    if (e.type == EventConfig::Type::kCameraBlackout)
      out.push_back({e.from_s, e.to_s, {}, "blackout"});
    if (e.type == EventConfig::Type::kLeaderLoss)
      out.push_back({e.from_s, e.to_s, {}, "leader hidden"});
  }
  return out;
}

std::optional<double> Bound(const Scenario& s, const std::string& metric) {
  for (const auto& e : s.expectations) {
    if (e.metric == metric && e.max) return e.max;
  }
  return std::nullopt;
}

// landing.png: each landing vehicle's height and the clearance of the
// spot it sees and of the one it committed to.
Status WriteLandingPlot(const Scenario& s, const Recorder& rec, const std::vector<double>& t,
                        const std::filesystem::path& dir) {
  PlotSpec p;
  p.title = s.name + ": landing";
  p.x_label = "time (s)";
  p.y_label = "m";
  p.shaded = Shades(s);
  int i = 0;
  for (const auto& c : s.controllers) {
    if (c.formation_type()) continue;
    p.series.push_back(
        {c.vehicle + " height", t, rec.Series(c.vehicle + "_z"), kPalette[i % 5], 2});
    p.series.push_back({c.vehicle + " spot clearance", t,
                        rec.Series(c.vehicle + "_spot_clearance_m"), kPalette[(i + 1) % 5], 1});
    p.series.push_back({c.vehicle + " committed spot clearance", t,
                        rec.Series(c.vehicle + "_target_clearance_m"), kPalette[(i + 2) % 5], 1});
    ++i;
  }
  return WritePlotPng(p, dir / "landing.png");
}

}  // namespace

Status WriteRunPlots(const Scenario& s, const Recorder& rec, const std::filesystem::path& dir) {
  PlotSpec traj;
  traj.title = s.name + ": top-down trajectories";
  traj.x_label = "x (m)";
  traj.y_label = "y (m)";
  traj.equal_aspect = true;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const auto& v = s.vehicles[i].name;
    traj.series.push_back({v + " (true)", rec.Series(v + "_x"), rec.Series(v + "_y"),
                           kPalette[i % 5], 2, false, true});
  }
  for (const auto& c : s.controllers) {
    if (!c.formation_type()) continue;
    // The follower's estimate of its leader, in world coordinates.
    std::vector<double> ex = rec.Series(c.vehicle + "_est_leader_x"),
                        ey = rec.Series(c.vehicle + "_est_leader_y");
    traj.series.push_back(
        {c.vehicle + "'s estimate of leader", ex, ey, cv::Scalar(30, 30, 30), 1, true, false});
  }
  if (Status st = WritePlotPng(traj, dir / "trajectories.png"); !st.ok()) return st;
  const auto t = rec.Series("t");
  const bool formation = std::any_of(s.controllers.begin(), s.controllers.end(),
                                     [](const ControllerConfig& c) { return c.formation_type(); });
  if (!formation) return WriteLandingPlot(s, rec, t, dir);

  PlotSpec err;
  err.title = s.name + ": formation error";
  err.x_label = "time (s)";
  err.y_label = "error (m)";
  err.shaded = Shades(s);
  for (size_t i = 0; i < s.controllers.size(); ++i) {
    if (!s.controllers[i].formation_type()) continue;
    const auto& f = s.controllers[i].vehicle;
    err.series.push_back(
        {f + " true error", t, rec.Series(f + "_formation_err"), kPalette[i % 5], 2});
  }
  if (auto b = Bound(s, "formation_error_max")) err.hlines.push_back({*b, "max bound"});
  if (auto b = Bound(s, "formation_error_rms")) err.hlines.push_back({*b, "rms bound"});
  if (Status st = WritePlotPng(err, dir / "formation_error.png"); !st.ok()) return st;

  PlotSpec range;
  range.title = s.name + ": range to leader";
  range.x_label = "time (s)";
  range.y_label = "range (m)";
  range.shaded = Shades(s);
  for (const auto& c : s.controllers) {
    if (!c.formation_type()) continue;
    range.series.push_back(
        {c.vehicle + " true", t, rec.Series(c.vehicle + "_range_true"), kPalette[0], 2});
    range.series.push_back(
        {c.vehicle + " estimated", t, rec.Series(c.vehicle + "_range_est"), kPalette[1], 1});
  }
  return WritePlotPng(range, dir / "range.png");
}

}  // namespace uavtb::scenarios
