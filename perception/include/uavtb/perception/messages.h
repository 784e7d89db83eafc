// Messages between perception and control: plain structs, stamp first.
// `stamp` is when the data was measured (the frame's exposure); `available`
// is when a consumer may see it (stamp + the pipeline's compute latency).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/tick.h"
#include "uavtb/core/types.h"

namespace uavtb::perception {

struct Detection {
  // Continuous pixel coordinates (CameraModel's: pixel (i, j) covers
  // [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5]); edges may be fractional. A blob
  // covering columns c0..c1 has box.x = c0 - 0.5 and box.width = c1 - c0 + 1;
  // its centre is box.x + box.width / 2. (cv::Rect(box) for drawing rounds.)
  cv::Rect2d box;
  Vec2 centroid_px = Vec2::Zero();  // mean of the blob's pixel centres
  double area_px = 0;               // pixels in the blob
  double score = 0;                 // detector confidence in [0, 1]
};
using Detections = std::vector<Detection>;

enum class TrackState { kTracked, kCoasting, kLost };
const char* TrackStateName(TrackState s);

// The follower's estimate of its leader.
struct LeaderEstimate {
  Tick stamp = 0;
  Tick available = 0;
  TrackState state = TrackState::kLost;
  bool has_measurement = false;  // this update used a detection
  Vec3 p_world = Vec3::Zero();   // estimated leader position (world frame)
  Vec3 v_world = Vec3::Zero();   // estimated leader velocity
  double heading_rad = 0;        // estimated leader heading (from velocity)
  Vec3 p_cam = Vec3::Zero();     // last measured relative position, camera frame
  double range_m = 0;            // estimated range from the follower
  Detection detection;           // the detection used (if has_measurement)
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

// The landing-spot pipeline's estimate (perception/landing/landing_spot.h):
// the spot it chose in the frame, as a ground point, and how clear the
// point the landing controller committed to still is.
struct LandingSpotEstimate {
  Tick stamp = 0;
  Tick available = 0;
  bool valid = false;              // a frame was processed (a dropped frame is not)
  bool found = false;              // some free ground in view, and its ground point known
  bool accepted = false;           // clearance_m >= the pipeline's required radius
  Vec3 spot_world = Vec3::Zero();  // the spot's ground point (world frame)
  double clearance_m = 0;          // its free radius
  Vec2 spot_px = Vec2::Zero();     // the spot in the frame (for overlays)
  double clearance_px = 0;
  // This frame's distance (not the average over frames) from the expected
  // target, the controller's committed spot re-projected into the frame, to
  // the nearest obstacle in view; < 0 when none was given or it lies
  // outside the view.
  double target_clearance_m = -1;
  // The frame's obstacle mask (CV_8UC1 on the cut's grid, 255 = obstacle;
  // this message's own copy), for overlays; empty when none was made.
  cv::Mat obstacle_mask;
};

// Where a target is expected (world frame): a controller's held estimate of
// it, or without one where its formation's topology puts it. The prior of
// pipelines that search a window (PipelineInput::expected_target_world) and
// the point a gimbal turns its camera to.
struct TargetPrior {
  Tick stamp = 0;
  Vec3 p_world = Vec3::Zero();
};

}  // namespace uavtb::perception
