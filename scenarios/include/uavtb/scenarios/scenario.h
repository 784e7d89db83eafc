// Scenario: the immutable, validated description of one run, loaded from a
// scenario YAML file (every key is documented in docs/scenarios.md).
// Units: metres, seconds, degrees where a key says `_deg`, Hz where `_hz`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "uavtb/control/formation_controller.h"
#include "uavtb/control/gimbal.h"
#include "uavtb/control/landing_controller.h"
#include "uavtb/control/leader_select.h"
#include "uavtb/control/radio_link.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/landing/landing_spot.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"
#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/render/inject/lens_distortion.h"
#include "uavtb/render/inject/motion_blur.h"
#include "uavtb/render/inject/noise.h"
#include "uavtb/render/inject/occlusion.h"
#include "uavtb/render/inject/photometric.h"
#include "uavtb/render/inject/sensor.h"
#include "uavtb/render/inject/subframe_blur.h"
#include "uavtb/render/inject/timing.h"
#include "uavtb/render/renderer.h"
#include "uavtb/sim/autopilot.h"
#include "uavtb/sim/navigation.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {

struct VehicleConfig {
  std::string name;
  std::string type = "quadrotor";
  Vec3 start_pos = Vec3(0, 0, 30);
  double start_yaw_deg = 0;
  Vec3 livery_rgb = Vec3(1.0, 0.35, 0.0);
  // Drawn as a catalogue airframe, flown as the template's quadrotor.
  std::optional<sim::AirframeSkin> airframe;
  sim::AutopilotOptions autopilot;
  std::vector<sim::Waypoint> path;  // empty: hover at start (or under a controller)
  // This vehicle's navigation (overrides the scenario's `navigation`).
  std::optional<sim::NavigationOptions> navigation;
  int line = 0;  // source line, for messages
};

// pipeline: leader_moments (docs/scenarios.md, leader_moments): which stages
// run, where the pose/identification tables come from, and the options.
struct LeaderMomentsConfig {
  std::string identify = "zernike";  // none | hu | crm | zernike
  std::string pose = "zernike_lut";  // none | hu_lut | crm_lut | zernike_lut
  // The tables: 1 or 2 (Database-1 / -2 grids, rendered at build time from
  // the target's airframe), or a PoseTable file (db_file set, grid 0).
  int db_grid = 2;
  std::filesystem::path db_file;
  double db_range_m = 0;  // range of the built renders; 0: the controller offset's length
  // `arithmetic`: float (perception/'s kernels) or dm642 (the fixed-point
  // kernels, perception/dm642/leader_kernels.h; docs/dm642.md).
  std::string arithmetic = "float";
  // `latency`: fixed (the camera's latency_ms) or dm642_model (the DM642
  // timing model's time for each frame is its latency, and frames that
  // arrive while the board is busy are dropped; needs arithmetic dm642).
  std::string latency = "fixed";
  struct Dm642Model {
    double cpu_clock_mhz = 600;    // DM642-600
    double emif_efficiency = 0.5;  // dm642::Options::emif_efficiency
    double extra_ms = 0;           // per frame, for work the model leaves out (the stabiliser)
  } dm642_model;
  perception::LeaderMomentsOptions options;
  bool needs_table() const { return identify != "none" || pose != "none"; }
};

struct PerceptionConfig {
  std::string pipeline = "color_blob";  // color_blob | leader_moments | landing_spot
  double latency_ms = 30.0;             // declared compute latency
  // Vehicle the pipeline looks for (labels/metrics only); empty for
  // landing_spot, which looks for ground.
  std::string target;
  perception::ColorBlobPipelineOptions color_blob;
  LeaderMomentsConfig leader_moments;
  perception::LandingSpotOptions landing_spot;
  bool leader() const { return pipeline != "landing_spot"; }
};

// The options of one injector type (docs/injectors.md); the alternative held
// says which injector it is.
using InjectorOptions = std::variant<
    render::GaussianNoiseOptions, render::SpeckleNoiseOptions, render::PoissonNoiseOptions,
    render::MotionBlurOptions, render::ExposureBlurOptions, render::RollingShutterOptions,
    render::DefocusOptions, render::LensDistortionOptions, render::VignettingOptions,
    render::GammaExposureOptions, render::IlluminationChangeOptions, render::JpegOptions,
    render::DeadPixelsOptions, render::FixedPatternNoiseOptions, render::OcclusionOptions,
    render::FrameDropOptions, render::FrameFreezeOptions, render::LatencyJitterOptions>;

// One entry of a camera's injector chain: its type and options, applied in
// list order to every frame of the camera.
struct InjectorConfig {
  std::string type;  // the YAML `type`, e.g. "gaussian_noise"
  InjectorOptions options;
  int line = 0;
};

struct CameraConfig {
  std::string name;
  std::string vehicle;
  sim::CameraMount mount;  // name, pos, rpy, fovy, width, height
  double rate_hz = 15.0;
  bool depth = false, segmentation = false;
  // mode: ir: a thermal camera (grey frames; docs/scenarios.md, Infrared cameras).
  std::optional<render::IrOptions> ir;
  std::optional<PerceptionConfig> perception;
  std::vector<InjectorConfig> injectors;
  int line = 0;
};

struct ControllerConfig {
  std::string type = "formation";  // formation | landing
  std::string vehicle;             // the vehicle it flies
  std::string
      camera;  // camera whose perception feeds it ("nose" on that vehicle); empty: radio only
  std::string leader;  // the vehicle it follows (the camera's target, or the radio's sender)
  double rate_hz = 50.0;
  control::FormationOptions formation;
  // What it follows: the camera's estimate, the leader's radio messages, or both.
  control::LeaderSource source = control::LeaderSource::kVision;
  std::optional<control::RadioOptions> radio;    // required unless source is vision
  std::optional<control::GimbalOptions> gimbal;  // steers `camera` towards the expected leader
  control::LandingOptions landing;               // type landing
  bool formation_type() const { return type == "formation"; }
  int line = 0;
};

struct EventConfig {
  enum class Type { kPathChange, kCameraBlackout, kLeaderLoss, kRadioLoss };
  Type type = Type::kPathChange;
  double at_s = 0;              // path_change
  double from_s = 0, to_s = 0;  // camera_blackout, leader_loss, radio_loss
  std::string vehicle;          // path_change, leader_loss; radio_loss: the receiver (empty: all)
  std::string camera;           // camera_blackout: "<vehicle>/<camera>"
  std::vector<sim::Waypoint> path;
  int line = 0;
};

struct ExpectationConfig {
  std::string metric;              // see docs/scenarios.md, Metrics
  std::optional<double> min, max;  // bounds, inclusive
  int line = 0;
};

struct OutputConfig {
  bool video = true;
  double record_rate_hz = 50.0;  // timeseries.csv rows per second
  std::string video_camera;      // default: the first camera with perception
};

struct Scenario {
  std::filesystem::path source;  // the file it came from ("<default>" if compiled in)
  std::string name;
  std::string description;        // free text, for people (optional)
  std::vector<std::string> tags;  // e.g. "slow": `uavtb regress --skip-tag slow` leaves it out
  std::uint64_t seed = 1;
  std::vector<std::uint64_t> seeds;  // optional list for regression runs
  double duration_s = 60.0;
  double physics_dt_s = 0.002;
  double metrics_after_s = 5.0;            // settling time excluded from formation metrics
  std::filesystem::path world_file;        // resolved, exists
  std::filesystem::path vehicle_template;  // resolved, exists
  std::vector<VehicleConfig> vehicles;
  std::vector<sim::ActorSpec> actors;
  // Seeded actors drawn per run seed and added after `actors` (sim/layout.h):
  // the landing area's structure and a crowd.
  std::optional<sim::LandingAreaOptions> layout;
  std::optional<sim::CrowdOptions> crowd;
  std::vector<CameraConfig> cameras;
  std::vector<ControllerConfig> controllers;
  std::vector<EventConfig> events;
  std::vector<ExpectationConfig> expectations;
  // What every vehicle knows of its own state (sim/navigation.h,
  // docs/scenarios.md, navigation): by default a small UAV's GNSS/INS.
  sim::NavigationOptions navigation;
  // Wind felt by every vehicle (default: light gusts, so seeds differ); nullopt: calm.
  std::optional<sim::WindOptions> wind = sim::WindOptions{};
  // Sun, time of day, sky light and ground material (changes nothing by default).
  sim::EnvironmentOptions environment;
  // `msaa_samples`: the colour pass's MSAA samples; unset: the world file's.
  std::optional<int> msaa_samples;
  OutputConfig output;
};

}  // namespace uavtb::scenarios
