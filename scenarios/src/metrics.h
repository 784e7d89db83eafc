// Run metrics: accumulated while the loop runs, computed from ground truth
// (metrics only, never fed back). Names are the ones docs/scenarios.md lists.
#pragma once

#include <vector>

#include "uavtb/perception/messages.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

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

  std::vector<MetricValue> Finish() const;

 private:
  double after_s_;
  double sum_sq_ = 0, max_ = 0, last_ = 0;
  long n_ = 0;
  double lost_total_s_ = 0, lost_run_s_ = 0, lost_longest_s_ = 0, tracked_s_ = 0, time_s_ = 0;
  double range_sq_ = 0, bearing_sq_ = 0;
  long range_n_ = 0, bearing_n_ = 0;
};

// Combines per-follower metrics: the worst follower decides (largest error
// and lost time, smallest tracked fraction). A metric without samples is NaN
// (null in report.json), so an expectation on it fails.
std::vector<MetricValue> WorstOf(const std::vector<MetricsAccumulator>& followers);

// Checks each expectation against the metrics (a missing metric fails).
std::vector<ExpectationResult> CheckExpectations(const std::vector<ExpectationConfig>& expectations,
                                                 const std::vector<MetricValue>& metrics);

}  // namespace uavtb::scenarios
