// Leader tracker: turns detections into a filtered leader estimate.
//
// Bearing from the pixel ray through the detection centre; range from apparent
// size: range = f * span / width_px with the leader's known span. The
// measurement, rotated into the world frame with the follower's own (ego) pose,
// feeds a constant-velocity Kalman filter (state: position, velocity) whose
// measurement covariance is anisotropic (range is much less certain than
// bearing). Track state: tracked while detections arrive, coasting up to
// `coast_s` without one, lost after that (ARCHITECTURE.md: a lost track is a
// value, not an error).
#pragma once

#include "uavtb/core/status.h"
#include "uavtb/perception/messages.h"
#include "uavtb/render/camera_model.h"

namespace uavtb::perception {

struct LeaderTrackerOptions {
  double leader_span_m = 0.58;      // width of the leader seen from behind
  double bearing_sigma_px = 1.0;    // measurement noise, pixels
  double size_sigma_px = 1.0;       // width noise, pixels
  double accel_sigma = 2.0;         // process noise, m/s^2 (white acceleration)
  double coast_s = 1.0;             // coasting before the track is declared lost
  double gate_sigma = 5.0;          // Mahalanobis gate for associating detections
  double min_heading_speed = 1.0;   // below this the heading estimate is held
  Status Validate() const;
};

class LeaderTracker {
 public:
  explicit LeaderTracker(const LeaderTrackerOptions& options);

  // One update at the frame's stamp. `ego` is the follower's own state at
  // exposure; `camera` gives intrinsics and the mount.
  LeaderEstimate Update(const Detections& detections, const render::CameraModel& camera,
                        const VehicleState& ego, Tick stamp);
  void Reset();

 private:
  LeaderTrackerOptions opt_;
  bool initialised_ = false;
  Tick last_stamp_ = 0;
  Tick last_measurement_ = 0;
  Eigen::Matrix<double, 6, 1> x_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
  double heading_ = 0;
};

}  // namespace uavtb::perception
