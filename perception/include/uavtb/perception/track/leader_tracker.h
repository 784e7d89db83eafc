// Leader tracker: turns detections into a filtered leader estimate.
//
// Bearing from the pixel ray through the detection's box centre; range from
// apparent size with the leader's known span: depth z = fx * span / width_px
// (pinhole: a segment of length span across the line of sight at depth z
// covers fx * span / z pixels), and the measured point is the centre ray
// scaled to that depth. The measurement, rotated into the world frame with
// the follower's own (ego) pose, feeds a constant-velocity Kalman filter
// (state: position, velocity) whose measurement covariance is anisotropic
// (range is much less certain than bearing). Track state: tracked while
// detections arrive, coasting up to `coast_s` without one, lost after that
// (ARCHITECTURE.md: a lost track is a value, not an error).
#pragma once

#include <optional>

#include "uavtb/core/status.h"
#include "uavtb/perception/messages.h"
#include "uavtb/render/camera_model.h"

namespace uavtb::perception {

struct LeaderTrackerOptions {
  // Width of the leader seen from behind. Default: the testbed quadrotor
  // (sim::QuadrotorParams), rotor discs of radius r = 0.127 m on arms of
  // a = 0.225 m at ±45°: 2·a·sin 45° + 2·r = 0.572 m.
  double leader_span_m = 0.572;
  // When true the span follows the aspect angle alpha (leader heading minus
  // line-of-sight azimuth) of an X quadrotor, 2·a·max(|sin b|, |cos b|) + 2·r
  // with b = 45° - alpha and a derived from leader_span_m; it grows by ~23 %
  // at 45° aspect. Off by default: in the rendered leader_follower scenario
  // the leader banks in the turn (narrowing it about as much as the aspect
  // widens it) while the velocity heading lags, and the model made the range
  // worse there (formation error RMS / max 0.79 / 2.13 m with it, 0.64 /
  // 1.78 m without).
  bool quad_x_aspect = false;
  double leader_rotor_radius_m = 0.127;
  // Added to the detection's box width before range-from-size. With the
  // detector's sub-pixel edges the width is unbiased to within ~3 % on
  // synthetic and rendered leaders at 10-30 m (tests/perception), so 0; a
  // calibration knob for other detectors or liveries.
  double width_correction_px = 0.0;
  // Narrower detections carry no usable range (a leader hovering level shows
  // its 8 mm rotor discs edge-on: a few pixels, ranges of 100+ m): bearing-only
  // updates while tracked, never used to start a track.
  double min_width_px = 3.0;
  double bearing_sigma_px = 1.0;  // measurement noise, pixels
  double size_sigma_px = 1.0;     // width noise, pixels
  double accel_sigma = 3.0;       // process noise, m/s^2 (white acceleration)
  // m/s, spread of the velocity prior when a track starts (the prior's mean is
  // the follower's own velocity).
  double init_speed_sigma = 5.0;
  double coast_s = 1.0;     // coasting before the track is declared lost
  double gate_sigma = 5.0;  // Mahalanobis gate for associating detections
  // Below this horizontal speed, or below three times the velocity's standard
  // deviation, the heading estimate is held. 2.5 m/s: a stopping leader's
  // velocity estimate (range noise ~0.2 m/s rms along the line of sight) would
  // otherwise swing the heading, and the formation offset with it, around.
  double min_heading_speed = 2.5;
  Status Validate() const;
};

class LeaderTracker {
 public:
  explicit LeaderTracker(const LeaderTrackerOptions& options);

  // One update at the frame's stamp. `ego` is the follower's own state at
  // exposure; `camera` gives intrinsics and the mount. The track is tracked
  // when this update used a detection, coasting while the time since the last
  // used detection is <= coast_s, and lost on the first update after that;
  // the next detection after lost starts a new track.
  LeaderEstimate Update(const Detections& detections, const render::CameraModel& camera,
                        const VehicleState& ego, Tick stamp);
  void Reset();
  // True while a track exists (tracked or coasting).
  bool tracking() const { return initialised_; }
  // The track's position predicted to `stamp` (constant velocity), or
  // nullopt without a track.
  std::optional<Vec3> PredictedPosition(Tick stamp) const;

 private:
  struct Measurement;
  void Predict(Tick stamp);
  double SpanM(double los_azimuth_rad) const;

  LeaderTrackerOptions opt_;
  bool initialised_ = false;
  Tick last_stamp_ = 0;
  Tick last_measurement_ = 0;
  Eigen::Matrix<double, 6, 1> x_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
  double heading_ = 0;
  bool heading_valid_ = false;  // heading_ came from this track's velocity
  Vec3 p_cam_last_ = Vec3::Zero();
};

}  // namespace uavtb::perception
