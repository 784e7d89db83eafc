#include "metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavtb::scenarios {

void MetricsAccumulator::AddFormation(double t_s, double error_m) {
  last_ = error_m;
  if (t_s < after_s_) return;
  sum_sq_ += error_m * error_m;
  max_ = std::max(max_, error_m);
  ++n_;
}

void MetricsAccumulator::AddTrackState(perception::TrackState state, double dt_s) {
  time_s_ += dt_s;
  if (state == perception::TrackState::kLost) {
    lost_total_s_ += dt_s;
    lost_run_s_ += dt_s;
    lost_longest_s_ = std::max(lost_longest_s_, lost_run_s_);
  } else {
    lost_run_s_ = 0;
    if (state == perception::TrackState::kTracked) tracked_s_ += dt_s;
  }
}

void MetricsAccumulator::AddRange(double estimated_m, double true_m) {
  range_sq_ += (estimated_m - true_m) * (estimated_m - true_m);
  ++range_n_;
}

void MetricsAccumulator::AddBearing(double error_deg) {
  bearing_sq_ += error_deg * error_deg;
  ++bearing_n_;
}

std::vector<MetricValue> MetricsAccumulator::Finish() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto rms = [nan](double sq, long n) {
    return n > 0 ? std::sqrt(sq / static_cast<double>(n)) : nan;
  };
  return {
      {"formation_error_rms", rms(sum_sq_, n_)},
      {"formation_error_max", n_ > 0 ? max_ : nan},
      {"final_formation_error", last_},
      {"longest_lost_s", lost_longest_s_},
      {"time_lost_s", lost_total_s_},
      {"time_tracked_fraction", time_s_ > 0 ? tracked_s_ / time_s_ : nan},
      {"range_error_rms", rms(range_sq_, range_n_)},
      {"bearing_error_rms_deg", rms(bearing_sq_, bearing_n_)},
  };
}

std::vector<MetricValue> WorstOf(const std::vector<MetricsAccumulator>& followers) {
  std::vector<MetricValue> out;
  for (const auto& f : followers) {
    const std::vector<MetricValue> m = f.Finish();
    if (out.empty()) {
      out = m;
      continue;
    }
    for (size_t i = 0; i < m.size(); ++i) {
      double& v = out[i].value;
      // NaN (no samples) propagates: std::min/max would hide it.
      if (std::isnan(v) || std::isnan(m[i].value)) {
        v = std::numeric_limits<double>::quiet_NaN();
      } else if (m[i].name == "time_tracked_fraction") {
        v = std::min(v, m[i].value);
      } else {
        v = std::max(v, m[i].value);
      }
    }
  }
  if (out.empty()) out = MetricsAccumulator(0).Finish();  // no followers: all NaN
  return out;
}

std::vector<ExpectationResult> CheckExpectations(const std::vector<ExpectationConfig>& expectations,
                                                 const std::vector<MetricValue>& metrics) {
  std::vector<ExpectationResult> out;
  for (const auto& e : expectations) {
    ExpectationResult r;
    r.metric = e.metric;
    r.min = e.min;
    r.max = e.max;
    const auto it = std::find_if(metrics.begin(), metrics.end(),
                                 [&](const MetricValue& m) { return m.name == e.metric; });
    if (it == metrics.end()) {
      r.pass = false;
    } else {
      r.value = it->value;
      r.pass =
          !std::isnan(r.value) && (!e.min || r.value >= *e.min) && (!e.max || r.value <= *e.max);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace uavtb::scenarios
