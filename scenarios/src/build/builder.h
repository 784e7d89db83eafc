// Builds the mutable run state from a validated Scenario: the World (MJCF
// composed from the world file, vehicle template and cameras), the renderer,
// one stage per camera (perception pipeline, delay line) and per controller.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dm642_latency.h"
#include "uavtb/control/formation_controller.h"
#include "uavtb/control/gimbal.h"
#include "uavtb/control/leader_select.h"
#include "uavtb/control/radio_link.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"
#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/subframes.h"
#include "uavtb/render/renderer.h"
#include "uavtb/scenarios/run/scheduler.h"
#include "uavtb/scenarios/scenario.h"
#include "uavtb/sim/autopilot.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {

struct CameraStage {
  const CameraConfig* config = nullptr;
  std::string full_name;  // "<vehicle>/<camera>"
  int vehicle = -1;       // index into the world's vehicles
  int schedule_id = -1;
  render::CameraModel model;
  render::RenderRequest request;
  std::unique_ptr<render::InjectorChain> injectors;  // null when the chain is empty
  // Re-renders for exposure_blur / rolling_shutter; null unless the chain needs them.
  std::unique_ptr<render::WorldSubframeSource> subframes;
  // Perception (optional).
  std::unique_ptr<perception::LeaderPipeline> pipeline;
  // The same pipeline when it is leader_moments (its stage times), else null.
  perception::LeaderMomentsPipeline* moments = nullptr;
  Tick latency = 0;
  int target_label_id = 0;  // labels/metrics only
  DelayLine<perception::LeaderEstimate> estimates;
  Tick last_available = 0;  // frames reach perception in order, whatever their delay
  // latency: dm642_model: each frame's latency is the DM642 timing model's
  // time for it (replacing `latency`), and a frame that reaches the board
  // while it is still busy with an earlier one is dropped unprocessed.
  std::optional<Dm642Latency> dm642;
  Tick busy_until = 0;
  long frames_busy = 0;             // frames dropped because the board was busy
  std::vector<double> modelled_ms;  // per processed frame
  // Statistics.
  long frames = 0, frames_dropped = 0, frames_with_detection = 0, frames_target_visible = 0;
};

struct ControllerStage {
  const ControllerConfig* config = nullptr;
  int vehicle = -1;
  int camera_stage = -1;    // index into RunState::cameras; -1: radio only
  int leader_vehicle = -1;  // the vehicle it follows (radio sender; metrics)
  int schedule_id = -1;
  // The leader's radio (source radio or both): the sender's model, its
  // schedule, and the messages on their way (visible after the latency).
  std::optional<control::RadioLink> radio;
  int radio_schedule_id = -1;
  Tick radio_latency = 0;
  DelayLine<control::RadioMessage> radio_messages;
  // The gimbal's pan and tilt (config->gimbal set).
  control::GimbalState gimbal;
  control::FormationState state;
  control::VelocityCommand command;
  perception::LeaderEstimate last_estimate;
  bool has_estimate = false;
};

struct VehicleRuntime {
  std::unique_ptr<sim::Autopilot> autopilot;
  bool controlled = false;  // flown by a formation controller
};

struct RunState {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<Scheduler> scheduler;
  std::vector<VehicleRuntime> vehicles;
  std::vector<CameraStage> cameras;
  std::vector<ControllerStage> controllers;
  std::vector<std::string> notes;
  std::uint64_t seed = 0;
};

StatusOr<std::unique_ptr<RunState>> BuildRun(const Scenario& scenario, std::uint64_t seed);

// Silhouettes of a leader airframe at the poses of a table grid, and the
// tables built from them, shared by the cameras of one run.
struct LeaderViews {
  std::vector<perception::PoseAngles> poses;
  std::vector<cv::Mat> masks;    // CV_8UC1, 255 on the leader, cropped to it
  std::vector<double> areas_px;  // coverage-weighted areas (CutLeaderSilhouette)
};
struct LeaderTables {
  std::map<std::string, LeaderViews> views;
  std::map<std::string, std::shared_ptr<const perception::PoseTable>> tables;
};

// Camera `c`'s perception pipeline (c.perception set). For leader_moments
// its tables: loaded from db_file, or rendered (builder_leader_table.cc).
StatusOr<std::unique_ptr<perception::LeaderPipeline>> MakePipeline(const Scenario& s,
                                                                   const CameraConfig& c,
                                                                   LeaderTables& cache);

// True while a radio_loss event covers receiver `vehicle` at `now`.
bool RadioLost(const Scenario& scenario, const std::string& vehicle, Tick now);

// Applies the scenario's time-triggered events due at tick `now`.
void ApplyEvents(const Scenario& scenario, Tick now, RunState& run);
// True while a camera_blackout event covers `camera` at `now`.
bool CameraBlackedOut(const Scenario& scenario, const std::string& camera, Tick now);

}  // namespace uavtb::scenarios
