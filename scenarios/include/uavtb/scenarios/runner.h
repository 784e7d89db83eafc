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
#include "uavtb/scenarios/report.h"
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

// Errors found while building (e.g. an MJCF error in a world file) come back
// as a Status before anything is written.
StatusOr<RunResult> RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace uavtb::scenarios
