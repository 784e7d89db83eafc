// Run metrics: accumulated while the loop runs, computed from ground truth
// (metrics only, never fed back). Names are the ones docs/scenarios.md lists.
#pragma once

#include <deque>
#include <limits>
#include <vector>

#include "uavtb/perception/messages.h"
#include "uavtb/scenarios/report.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// Delay between a leader turn and the follower noticing it: the time from
// the leader's true yaw first differing by kThresholdDeg from its value
// before the turn to the follower's estimated leader heading first differing
// by kThresholdDeg, the same way, from the estimate at that time. "Before
// the turn" is the start of the last kSteady_s window over which the true
// yaw stayed within kSteadyBandDeg. A turn whose estimate never gets there
// before the yaw is steady again counts the whole time it took.
class TurnDetector {
 public:
  static constexpr double kThresholdDeg = 6.0;
  // 2 degrees: a leader that flies nose along its own course (a first-row
  // follower of six_vehicle_topology) wanders 1 to 2 degrees over 2 s on a
  // straight leg, and with a 1 degree band its first turn was never armed,
  // so never measured.
  static constexpr double kSteadyBandDeg = 2.0;
  static constexpr double kSteady_s = 2.0;

  void Add(double t_s, double true_yaw_rad, double est_heading_rad, bool est_valid);
  const std::vector<double>& delays_s() const { return delays_; }

 private:
  enum class Phase { kWaiting, kArmed, kTurning };
  Phase phase_ = Phase::kWaiting;
  bool started_ = false, est_started_ = false;
  double true_last_ = 0, true_unwrapped_ = 0, est_last_ = 0, est_unwrapped_ = 0;
  double anchor_true_ = 0, anchor_est_ = 0, turn_t_ = 0, sign_ = 1;
  struct Sample {
    double t, yaw, est;  // unwrapped
    bool est_valid;
  };
  std::deque<Sample> window_;  // the last kSteady_s
  std::vector<double> delays_;
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double metrics_after_s) : after_s_(metrics_after_s) {}

  // Formation error magnitude of one follower at time t (seconds).
  void AddFormation(double t_s, double error_m);
  // Track state the controller saw for one control period of dt seconds.
  void AddTrackState(perception::TrackState state, double dt_s);
  // A perception update with a measurement: estimated vs true range/bearing.
  void AddRange(double estimated_m, double true_m);
  void AddBearing(double error_deg);
  // The leader's true yaw and the follower's estimate of its heading (valid:
  // an estimate that is not lost) at time t, for turn_detection_delay_s.
  void AddHeading(double t_s, double true_yaw_rad, double est_heading_rad, bool est_valid);

  std::vector<MetricValue> Finish() const;

 private:
  double after_s_;
  double sum_sq_ = 0, max_ = 0, last_ = 0;
  long n_ = 0;
  double lost_total_s_ = 0, lost_run_s_ = 0, lost_longest_s_ = 0, tracked_s_ = 0, time_s_ = 0;
  double range_sq_ = 0, bearing_sq_ = 0;
  long range_n_ = 0, bearing_n_ = 0;
  TurnDetector turns_;
};

// What a landing controller achieved, judged from ground truth
// (docs/landing.md): NaN where it never got there.
struct LandingMetrics {
  // A touchdown succeeds with at least this true clearance (the 2 m).
  static constexpr double kSuccessClearanceM = 2.0;
  double decision_s = std::numeric_limits<double>::quiet_NaN();  // first commit
  double touchdown_s = std::numeric_limits<double>::quiet_NaN();
  double touchdown_clearance_m = std::numeric_limits<double>::quiet_NaN();
  int aborts = 0;
  bool forced = false;
  // Below 10 m, before touchdown; NaN with nobody in the scene.
  double closest_person_m = std::numeric_limits<double>::quiet_NaN();
  // Per control period of the hover evaluation (LandingObserverStage);
  // hover_parallax_px is their median (NaN without any).
  std::vector<double> hover_parallax_samples_px;
  // landing_success (1 or 0), touchdown_clearance_m, time_to_decision_s,
  // time_to_touchdown_s, landing_aborts, landing_forced, closest_person_m,
  // hover_parallax_px.
  std::vector<MetricValue> Finish() const;
};

// The worst of several landings (least success and clearance, most time
// and aborts); none: no values.
std::vector<MetricValue> WorstLanding(const std::vector<const LandingMetrics*>& landings);

// Combines per-follower metrics: the worst follower decides (largest error
// and lost time, smallest tracked fraction). A metric without samples is NaN
// (null in report.json), so an expectation on it fails; except that a
// follower whose leader never turned leaves turn_detection_delay_s to the
// others.
std::vector<MetricValue> WorstOf(const std::vector<MetricsAccumulator>& followers);

// Checks each expectation against the metrics (a missing metric fails).
std::vector<ExpectationResult> CheckExpectations(const std::vector<ExpectationConfig>& expectations,
                                                 const std::vector<MetricValue>& metrics);

}  // namespace uavtb::scenarios
