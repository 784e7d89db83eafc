// What a run reports (docs/outputs.md, report.json and timing.json): its
// metrics, the expectations and their verdicts, per-camera statistics and
// per-stage timings. The runner returns it; workflows read it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace uavtb::scenarios {

struct MetricValue {
  std::string name;
  double value = 0;
};

struct ExpectationResult {
  std::string metric;
  std::optional<double> min, max;
  double value = 0;
  bool pass = false;
};

struct StageTiming {
  std::string stage;
  double total_ms = 0;
  double mean_ms = 0;
  double median_ms = 0;
  long calls = 0;
};

struct RunResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::vector<MetricValue> metrics;
  std::vector<ExpectationResult> expectations;
  bool passed = false;
  std::filesystem::path out_dir;
  double wall_s = 0;
  double real_time_factor = 0;
  std::vector<StageTiming> timings;
  std::vector<std::string> notes;  // rate roundings and other build remarks
  // Per camera with a pipeline: its frames, those perception processed
  // (latency: dm642_model drops the ones that reach a busy board) and the
  // median modelled time per processed frame (0 without the model).
  struct CameraRun {
    std::string camera;
    long frames = 0, processed = 0, dropped_busy = 0;
    double modelled_ms_median = 0;
  };
  std::vector<CameraRun> cameras;

  std::optional<double> Metric(const std::string& name) const;
};

}  // namespace uavtb::scenarios
