// Builds a run from a validated Scenario (docs/design.md, Stages and
// messages): the World (MJCF composed from the world file, vehicle template
// and cameras), the renderer, and the list of stages connected by name on
// the run's bus: per vehicle its navigation and autopilot, the scenario's
// events, per camera its rig, pipeline and observers, per controller its
// radio link, controller, gimbal and observer, the recorder, the physics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "run/recorder.h"
#include "uavtb/render/renderer.h"
#include "uavtb/scenarios/run/bus.h"
#include "uavtb/scenarios/run/metrics.h"
#include "uavtb/scenarios/run/scheduler.h"
#include "uavtb/scenarios/run/stage.h"
#include "uavtb/scenarios/scenario.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {

// Per camera, what the report says of it (filled while the run goes).
struct CameraStats {
  const CameraConfig* config = nullptr;
  std::string full_name;  // "<vehicle>/<camera>"
  Tick period = 0;
  render::RenderRequest request;
  int target_label_id = 0;  // labels/metrics only
  bool has_pipeline = false;
  // The pipeline's latency: fixed (latency_ms) or its own model's.
  Tick fixed_latency = 0;
  std::string latency_model;        // empty: fixed
  std::vector<double> modelled_ms;  // per processed frame (a latency model)
  long frames = 0, frames_dropped = 0, frames_with_detection = 0, frames_target_visible = 0;
  long frames_busy = 0;  // dropped because the modelled processor was busy
};

struct ControllerStats {
  const ControllerConfig* config = nullptr;
  Tick period = 0;
};

struct RunState {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<render::Renderer> renderer;
  Bus bus;
  // In firing order within a tick: the loop phase, then (unless the run
  // ends at this tick) the advance phase.
  std::vector<std::unique_ptr<Stage>> stages;
  // The stages that fly the world open loop (navigation, events,
  // autopilots, physics): what FrameProbe steps.
  std::vector<Stage*> open_loop;
  std::vector<CameraStats> cameras;          // scenario order
  std::vector<ControllerStats> controllers;  // scenario order
  // One per controller (follower); the report takes the worst of them.
  std::vector<MetricsAccumulator> metrics;
  // One per controller too; only landing controllers fill theirs.
  std::vector<LandingMetrics> landing;
  Recorder recorder{{}};           // timeseries.csv
  std::string injections;          // injections.jsonl
  std::vector<std::string> notes;  // rate roundings
  std::uint64_t seed = 0;
  Tick end = 0;       // the last tick
  bool stop = false;  // set by a stage: the run ends after this tick
};

StatusOr<std::unique_ptr<RunState>> BuildRun(const Scenario& scenario, std::uint64_t seed);

// Connects every stage (Stage::Connect) and checks the wiring. Call after
// the last stage was added and before the first tick.
Status ConnectStages(RunState& run);

// Inserts `stage` at the end of the loop phase (after the recorder).
void AddObserver(RunState& run, std::unique_ptr<Stage> stage);

// True while a radio_loss event covers receiver `vehicle` at `now`.
bool RadioLost(const Scenario& scenario, const std::string& vehicle, Tick now);
// True while a camera_blackout event covers `camera` at `now`.
bool CameraBlackedOut(const Scenario& scenario, const std::string& camera, Tick now);
// The label id of the object named `name` (0: none).
int LabelIdOf(const sim::World& world, const std::string& name);

}  // namespace uavtb::scenarios
