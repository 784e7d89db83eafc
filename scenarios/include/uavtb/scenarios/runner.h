// Runs one scenario: builds the world, cameras, perception pipelines and
// controllers, steps the closed loop on the integer tick, and writes the
// run's outputs (docs/outputs.md).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/render/frame.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// One frame of the capture camera as perception receives it (after the
// injectors and any blackout), with its ground truth: what `uavtb datagen`
// writes out.
struct CapturedFrame {
  Tick t = 0;
  const render::Frame* frame = nullptr;
  const render::GroundTruth* truth = nullptr;
  const std::vector<render::InjectionRecord>* injections = nullptr;
};

struct RunOptions {
  std::filesystem::path out_dir;      // empty: out/<scenario name>
  std::optional<std::uint64_t> seed;  // overrides the scenario's seed
  bool video = true;                  // also needs output.video in the scenario
  bool plots = true;
  bool write_outputs = true;  // false: compute metrics only (tests)
  bool progress = false;      // progress bar with ETA on stderr
  // Called for every frame of camera `capture_camera` ("<vehicle>/<camera>");
  // setting `stop` ends the run after this tick. An error aborts the run.
  std::string capture_camera;
  std::function<Status(const CapturedFrame&, bool& stop)> on_frame;
};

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

// Errors found while building (e.g. an MJCF error in a world file) come back
// as a Status before anything is written.
StatusOr<RunResult> RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace uavtb::scenarios
