// Pan/tilt camera gimbal steered towards the follower's leader: the held
// estimate of it, or without one where the formation topology puts it (the
// follower's position minus its prescribed offset turned into the leader's
// heading frame, GimbalTarget); the camera is turned so that its optical
// axis points there, at a limited rate and within limited angles, as the
// topology assignment of Mandava, Regentova and Selvaraj ("Real-time
// on-board object tracking for cooperative flight control") points each
// follower's camera at its leader.
//
// The gimbal adds to the camera's fixed mount (sim::CameraMount): mount
// angles (roll, pitch + tilt, yaw + pan), so pan turns about the body z axis
// (> 0 left) and tilt about the panned y axis (> 0 up). As a stabilised
// gimbal does, it holds its pointing in the world whatever the body does
// (its stabilisation loop is far faster than the 50 Hz controller, so the
// joints follow the body's attitude at once, within their limits); the
// pointing itself, azimuth and elevation of the optical axis in the world,
// slews towards the target at max_rate_deg_s. Without a roll axis the
// body's roll still turns the image.
#pragma once

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"

namespace uavtb::control {

struct GimbalOptions {
  double max_rate_deg_s = 60.0;  // per axis: a small brushless gimbal slews 60-100 deg/s
  double pan_limit_deg = 90.0;   // |pan| <= pan_limit_deg
  double tilt_limit_deg = 45.0;  // |tilt| <= tilt_limit_deg
  Status Validate() const;
};

struct GimbalState {
  bool pointing = false;       // false until the first step, which points at the target
  double azimuth_deg = 0.0;    // optical axis in the world: counter-clockwise from east
  double elevation_deg = 0.0;  // above the horizontal
  double pan_deg = 0.0;        // the joints that hold that pointing, within their limits
  double tilt_deg = 0.0;
};

// Where the topology expects the leader: p_follower - Rz(leader_heading) *
// offset (offset in the leader's heading frame: x ahead, y left, z up).
Vec3 ExpectedLeaderPosition(const Vec3& offset_leader_frame, const Vec3& p_follower_world,
                            double leader_heading_rad);

// The point the camera is turned to and the pipeline's prior: while the
// follower holds an estimate of its leader (tracked or coasting), the
// estimated leader brought to `now` along its estimated velocity (at most
// max_extrapolation_s ahead); without one, the topology's point
// (ExpectedLeaderPosition with `fallback_heading_rad`, the follower's own
// yaw). The topology's point is where the leader is only while the
// follower is in formation and knows the leader's heading: a chained
// follower whose own leader is still settling (2 to 3 s after a start from
// the hover, the course of a follower of the lead vehicle swings by up to
// 50 degrees), or a heading estimate of a slow leader that is tens of
// degrees off, would put it 10 to 20 m from the leader and turn the camera
// off a leader the pipeline is tracking (six_vehicle_topology, seed 1).
Vec3 GimbalTarget(const Vec3& offset_leader_frame, const VehicleState& ego,
                  const perception::LeaderEstimate* leader, Tick now, double fallback_heading_rad,
                  double max_extrapolation_s = 0.5);

struct GimbalInput {
  VehicleState ego;                 // the follower's own state
  Vec3 mount_pos_body = Vec3::Zero();
  Vec3 mount_rpy_deg = Vec3::Zero();  // the fixed mount the gimbal adds to
  Vec3 target_world = Vec3::Zero();   // the point to look at
};

// One step of dt seconds: the pointing slews towards the target (each of
// azimuth and elevation at most max_rate_deg_s * dt), and the joints are
// set to hold it from the body's current attitude, clamped to their limits.
GimbalState StepGimbal(const GimbalOptions& options, const GimbalInput& input,
                       const GimbalState& state, double dt);

// The mount angles (roll, pitch, yaw) in degrees the gimbal gives.
Vec3 GimbalMountRpy(const Vec3& mount_rpy_deg, const GimbalState& state);

}  // namespace uavtb::control
