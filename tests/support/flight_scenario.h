// A synthetic leader-follower flight for tracker tests: the leader flies
// straight, turns by a set angle at a constant rate, then flies straight; the
// follower trails 20 m behind in the leader's lagged heading frame, wobbling
// in position and attitude. Detections come from projecting the leader's four
// rotor discs through the follower's camera, then quantising the box edges
// with a random dither (what a thresholded, anti-aliased blob does).
#pragma once

#include <optional>

#include "uavtb/core/rng.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"
#include "uavtb/render/camera_model.h"

namespace uavtb::perception::testing {

struct LeaderTruth {
  Vec3 p_world;
  Vec3 v_world;
  double yaw_rad;
};

struct FlightOptions {
  double speed_mps = 6.0;
  double turn_start_s = 8.0;
  double turn_deg = 40.0;
  double turn_rate_deg_s = 20.0;
  double trail_m = 20.0;
  double follower_lag_s = 1.0;  // the follower's formation frame lags the leader's heading
};

class Flight {
 public:
  explicit Flight(const FlightOptions& options = {});

  LeaderTruth Leader(double t_s) const;
  VehicleState Follower(double t_s) const;
  double turn_end_s() const;

 private:
  double HeadingAt(double t_s) const;
  FlightOptions opt_;
};

// The forward camera of the follower: 640 x 480, fovy 60°, mounted 0.15 m
// ahead of the body origin, looking along body x.
render::CameraModel FollowerCamera();

// Continuous image extent (u_min, v_min, u_max, v_max) of the testbed
// quadrotor's rotor discs (arm 0.225 m, rotor radius 0.127 m, body pitched
// 8° nose down); nullopt when any rim point is behind the camera.
std::optional<Vec4> ProjectedExtent(const LeaderTruth& leader, const render::CameraModel& camera,
                                    const VehicleState& ego);

// A detection from an extent: each edge moves by a uniform dither in
// [-dither_px, dither_px] and is quantised to the pixels whose centres it
// covers.
Detection QuantisedDetection(const Vec4& extent, Rng& rng, double dither_px = 0.5);

}  // namespace uavtb::perception::testing
