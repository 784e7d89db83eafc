// Emergency landing-spot selection from a hovering UAV's camera: the method
// of Eendebak, van Eekeren and den Hollander, "Landing spot selection for
// UAV emergency landing", Proc. SPIE 8741 (2013): the largest disc below
// the vehicle free of people and 3-D structure. Per frame:
//
//  1. stabilise: Harris corners, KLT tracks kept across frames, RANSAC and
//     the normalised DLT (stabilize/stabilizer.h, LandingStabilizerOptions);
//  2. background: the running Gaussian warped by the homography
//     (landing/running_gaussian.h);
//  3. evidence X = |D| s(Sigma) (landing/obstacle_segmentation.h);
//  4. segmentation: a Potts min cut on X at a quarter of the frame;
//  5. selection: the distance map of free space averaged over the last 10
//     frames, the best spot near the centre (landing/spot_selection.h);
//     accepted when its clearance D-bar h / f is at least r_req (3 m), h the
//     height above the ground from the vehicle's navigation estimate.
//
// docs/landing.md tabulates every constant with its source.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/landing/obstacle_segmentation.h"
#include "uavtb/perception/landing/running_gaussian.h"
#include "uavtb/perception/landing/scene_nuc.h"
#include "uavtb/perception/landing/spot_selection.h"
#include "uavtb/perception/messages.h"
#include "uavtb/perception/stabilize/stabilizer.h"
#include "uavtb/render/frame.h"

namespace uavtb::perception {

// The paper's tracking: Harris (k = 0.04) corners, the 150 strongest at
// least 40 px apart, tracks kept and re-detected below 100 good tracks or
// every 20 frames, the inliers refitted by the normalised DLT. "The
// strongest" sets no relative floor: Harris' response spans many decades
// (a roof's corners against grass), so quality_level is 1e-6. The rest as
// the stabiliser's defaults.
StabilizerOptions LandingStabilizerOptions();

struct LandingSpotOptions {
  StabilizerOptions stabilizer = LandingStabilizerOptions();
  // Thermal frames: the scene-based non-uniformity correction first
  // (landing/scene_nuc.h), and with it the stabiliser usually on a point
  // grid (StabilizerOptions::grid_step_px).
  bool nuc = false;
  SceneNucOptions nuc_options;
  RunningGaussianOptions background;
  ObstacleEvidenceOptions evidence;
  ObstacleCutOptions cut;
  SpotSelectionOptions selection;
  double required_radius_m = 3.0;  // r_req, the paper's
  // No spot is reported before this many consecutive registered frames: the
  // background needs them to tell obstacles from ground (chosen: 1 / alpha).
  // A frame the stabiliser cannot register (textureless, black) restarts
  // the count, so a blind camera never reports free ground.
  int warmup_frames = 10;
  double ground_height_m = 0.0;  // the ground's z (world) below the vehicle
  // c: the image centre, or the nadir (where the navigation attitude says
  // straight down meets the image; the centre when it lies outside).
  bool centre_at_nadir = false;
  Status Validate() const;
};

enum class LandingStage { kGrey, kNuc, kStabilize, kBackground, kEvidence, kCut, kSelect };
inline constexpr int kLandingStageCount = 7;
const char* LandingStageName(LandingStage stage);

struct LandingSpot {
  Tick stamp = 0;
  bool found = false;     // some free ground in view, after the warm-up
  bool accepted = false;  // clearance_m >= required_radius_m
  cv::Point2d spot_px;    // frame pixels
  double clearance_px = 0;
  double clearance_m = 0;  // clearance_px h / f
  // The spot's ground point (world): the camera ray through it meeting the
  // ground plane, from the navigation estimate; unset when the ray misses.
  std::optional<Vec3> ground_world;
  // This frame's distance (m) from the expected target, re-projected into
  // the frame, to the nearest obstacle in view (the view's border does not
  // count; the frame's diagonal when there is none); < 0 without a target
  // or when it lies outside the view.
  double target_clearance_m = -1;
  cv::Mat obstacle_mask;  // CV_8UC1 on the cut's grid, 255 = obstacle
  cv::Mat mean_distance;  // D-bar, CV_32FC1, grid pixels
  EgoMotion motion;
};

// The message the landing controller reads (perception/messages.h); found
// only with a ground point.
LandingSpotEstimate ToMessage(const LandingSpot& spot, bool frame_valid);

class LandingSpotFinder {
 public:
  explicit LandingSpotFinder(const LandingSpotOptions& options);
  // One frame (CV_8UC3 or CV_8UC1) and the vehicle's navigation estimate at
  // its stamp; `expected_target_world` is the landing controller's
  // committed spot, whose clearance is reported. An invalid frame gives
  // found = false and leaves the models alone; a frame the stabiliser cannot
  // register restarts them.
  LandingSpot Process(const render::Frame& frame, const VehicleState& navigation,
                      const std::optional<Vec3>& expected_target_world = std::nullopt);
  void Reset();
  // Milliseconds per stage of the last Process call.
  const std::array<double, kLandingStageCount>& stage_ms() const { return stage_ms_; }
  const Stabilizer& stabilizer() const { return *stabilizer_; }

 private:
  double TargetClearancePx(const render::CameraModel& camera, const VehicleState& nav,
                           const cv::Mat& mask, const Vec3& target) const;

  LandingSpotOptions opt_;
  std::unique_ptr<Stabilizer> stabilizer_;
  SceneNuc nuc_;
  RunningGaussianBackground background_;
  SpotSelector selector_;
  std::array<double, kLandingStageCount> stage_ms_{};
  int registered_run_ = 0;  // consecutive registered frames
  cv::Mat grey_, corrected_, corrected8_;
};

}  // namespace uavtb::perception
