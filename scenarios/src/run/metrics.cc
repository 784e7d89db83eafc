#include "uavtb/scenarios/run/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavtb/core/frames.h"

namespace uavtb::scenarios {

void TurnDetector::Add(double t, double true_yaw, double est_heading, bool est_valid) {
  true_unwrapped_ = started_ ? true_unwrapped_ + WrapAngle(true_yaw - true_last_) : true_yaw;
  true_last_ = true_yaw;
  started_ = true;
  if (est_valid) {
    est_unwrapped_ =
        est_started_ ? est_unwrapped_ + WrapAngle(est_heading - est_last_) : est_heading;
    est_last_ = est_heading;
    est_started_ = true;
  }
  window_.push_back({t, true_unwrapped_, est_unwrapped_, est_valid});
  // The sample exactly kSteady_s back stays (to rounding), as the check below.
  while (window_.front().t < t - kSteady_s - 1e-9) window_.pop_front();
  double lo = window_.front().yaw, hi = lo;
  for (const Sample& w : window_) {
    lo = std::min(lo, w.yaw);
    hi = std::max(hi, w.yaw);
  }
  const bool steady =
      window_.front().t <= t - kSteady_s + 1e-9 && RadToDeg(hi - lo) < kSteadyBandDeg;
  const double threshold = DegToRad(kThresholdDeg);
  if (phase_ == Phase::kTurning) {
    if (est_valid && sign_ * (est_unwrapped_ - anchor_est_) >= threshold) {
      delays_.push_back(t - turn_t_);
      phase_ = Phase::kWaiting;
    } else if (steady) {
      delays_.push_back(t - turn_t_);  // missed: the whole turn
      phase_ = Phase::kWaiting;
    }
  }
  if (phase_ != Phase::kTurning && steady && est_valid && window_.front().est_valid) {
    phase_ = Phase::kArmed;
    anchor_true_ = window_.front().yaw;
    anchor_est_ = window_.front().est;
  } else if (phase_ == Phase::kArmed && std::abs(true_unwrapped_ - anchor_true_) >= threshold) {
    phase_ = Phase::kTurning;
    turn_t_ = t;
    sign_ = true_unwrapped_ > anchor_true_ ? 1.0 : -1.0;
  }
}

void MetricsAccumulator::AddHeading(double t_s, double true_yaw_rad, double est_heading_rad,
                                    bool est_valid) {
  if (t_s < after_s_) return;
  turns_.Add(t_s, true_yaw_rad, est_heading_rad, est_valid);
}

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
      {"turn_detection_delay_s",
       turns_.delays_s().empty()
           ? nan
           : *std::max_element(turns_.delays_s().begin(), turns_.delays_s().end())},
  };
}

std::vector<MetricValue> LandingMetrics::Finish() const {
  const bool landed = !std::isnan(touchdown_s);
  double hover_parallax_px = std::numeric_limits<double>::quiet_NaN();
  if (!hover_parallax_samples_px.empty()) {
    std::vector<double> v = hover_parallax_samples_px;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    hover_parallax_px = v[v.size() / 2];
  }
  return {
      {"landing_success", landed && touchdown_clearance_m >= kSuccessClearanceM ? 1.0 : 0.0},
      {"touchdown_clearance_m", touchdown_clearance_m},
      {"time_to_decision_s", decision_s},
      {"time_to_touchdown_s", touchdown_s},
      {"landing_aborts", static_cast<double>(aborts)},
      {"landing_forced", forced ? 1.0 : 0.0},
      {"closest_person_m", closest_person_m},
      {"hover_parallax_px", hover_parallax_px},
  };
}

std::vector<MetricValue> WorstLanding(const std::vector<const LandingMetrics*>& landings) {
  std::vector<MetricValue> out;
  for (const LandingMetrics* l : landings) {
    const std::vector<MetricValue> m = l->Finish();
    if (out.empty()) {
      out = m;
      continue;
    }
    for (size_t i = 0; i < m.size(); ++i) {
      double& v = out[i].value;
      const bool lower_is_worse = m[i].name == "landing_success" ||
                                  m[i].name == "touchdown_clearance_m" ||
                                  m[i].name == "closest_person_m" ||
                                  m[i].name == "hover_parallax_px";
      if (std::isnan(v) || std::isnan(m[i].value)) {
        v = std::numeric_limits<double>::quiet_NaN();
      } else {
        v = lower_is_worse ? std::min(v, m[i].value) : std::max(v, m[i].value);
      }
    }
  }
  return out;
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
      // A follower whose leader never turned has no turn to report: the
      // others' turns decide.
      if (m[i].name == "turn_detection_delay_s" && (std::isnan(v) || std::isnan(m[i].value))) {
        v = std::isnan(v) ? m[i].value : v;
        continue;
      }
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
