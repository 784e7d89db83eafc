// Formation controller: keeps the follower at an offset expressed in the
// estimated leader's heading frame, from estimates alone (no ground truth).
//
//   p_des = p_leader + Rz(heading_leader) * offset
//   v_cmd = kff * v_leader + kp * e + ki * ∫e + kd * de/dt,  e = p_des - p_follower
//   yaw_cmd = bearing from follower to the estimated leader (keeps it in view)
//
// Lost behaviour (declared): when the track is lost, hold the last velocity
// command for `lost_hold_s`, then hover (zero velocity, yaw held).
#pragma once

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"

namespace uavtb::control {

struct FormationOptions {
  Vec3 offset_leader_frame = Vec3(-20.0, 0.0, 0.0);  // metres: behind the leader
  double kp = 0.6, ki = 0.02, kd = 0.1;
  double kff = 1.0;               // feed-forward weight of the leader velocity
  double integrator_limit = 2.0;  // m/s of integral action
  double max_speed = 12.0;        // m/s, horizontal
  double max_climb = 3.0;         // m/s
  double lost_hold_s = 2.0;
  Status Validate() const;
};

enum class FormationMode { kFollowing, kCoasting, kLostHold, kLostHover };
const char* FormationModeName(FormationMode m);

struct FormationInput {
  Tick now = 0;
  perception::LeaderEstimate leader;  // latest available estimate (zero-order hold)
  VehicleState ego;                   // follower's own state
};

struct VelocityCommand {
  Tick stamp = 0;
  Vec3 v_world = Vec3::Zero();
  double yaw_rad = 0;
  FormationMode mode = FormationMode::kLostHover;
  Vec3 error_world = Vec3::Zero();  // p_des - p_follower as estimated
};

// Controller state, owned by the runner (STYLE.md: Drake habit).
struct FormationState {
  Vec3 integral = Vec3::Zero();
  Vec3 prev_error = Vec3::Zero();
  bool has_prev = false;
  Tick lost_since = -1;
  VelocityCommand last;
};

VelocityCommand ComputeFormation(const FormationOptions& options, const FormationInput& input,
                                 FormationState& state, double dt);

}  // namespace uavtb::control
