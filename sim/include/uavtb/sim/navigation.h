// A vehicle's knowledge of its own state: the output of its navigation
// system (GNSS-aided inertial navigation), the only view of its own state
// that its autopilot, perception and controllers get (ARCHITECTURE.md, Data
// flow). The simulator's true state goes to labels and metrics only.
//
// model: truth   the estimate is the true state (no error; today's numbers).
// model: gnss_ins, the error of a small UAV's GNSS-aided INS solution:
//   position    p_est = p(t - latency) + b_p + n_p: b_p a second-order
//               (critically damped) Gauss-Markov bias per axis (sigma
//               position_bias_sigma_m horizontal / vertical_bias_sigma_m,
//               time constant position_bias_tau_s: the slowly wandering
//               error of a single-frequency GNSS fix, which the filter cannot
//               see; second order because an INS's error is smooth: a
//               first-order process's steps, differenced between two camera
//               frames, look like a 0.3 m/s wobble of everything the vehicle
//               measures),
//               n_p white per solution (position_sigma_m / vertical_sigma_m:
//               what is left of the receiver's noise after the filter);
//   velocity    v_est = v(t - latency) + n_v, white per solution (velocity_sigma);
//   attitude    q_est = Rz(b_h + n_h) q(t - latency) Rx(b_r + n_r) Ry(b_p + n_p):
//               second-order Gauss-Markov biases (attitude_bias_sigma_deg roll and pitch,
//               heading_bias_sigma_deg yaw, attitude_bias_tau_s) and white
//               noise per solution (attitude_sigma_deg);
//   body rates  w_est = w(t - latency) + n_w, white every step
//               (rate_sigma_deg_s: the gyro's noise at the inner loop's rate).
// The biases evolve every physics step (a continuous process, so the
// estimate has no steps); the white terms are drawn once per solution, at
// rate_hz, and held until the next. Between solutions the estimate follows
// the motion, as an INS propagates between updates. GNSS outages (from
// dropout_start_s, dropout_s out of every dropout_every_s) let the position
// error drift: a velocity error drawn at the outage's start (sigma
// dropout_drift_mps per horizontal axis) integrates until the fix returns.
// Draws come from Rng(seed, "nav", "<vehicle>") only, in a fixed order per
// step, so a vehicle's errors do not depend on anything else in the run.
//
// Defaults: a u-blox-class single-frequency receiver fused with a MEMS IMU
// (PX4 EKF2-like): horizontal bias 0.5 m, vertical 1.0 m, 60 s; solution
// noise 0.02 / 0.03 m and 0.02 m/s at 50 Hz; roll/pitch bias 0.2 deg,
// heading 0.5 deg (30 s), 0.02 deg white; gyro 0.1 deg/s; no latency, no
// outages.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>

#include "uavtb/core/rng.h"
#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"
#include "uavtb/core/types.h"

namespace uavtb::sim {

struct NavigationOptions {
  enum class Model { kTruth, kGnssIns };
  Model model = Model::kGnssIns;
  double rate_hz = 50.0;
  double latency_ms = 0.0;
  double position_sigma_m = 0.02;
  double vertical_sigma_m = 0.03;
  double position_bias_sigma_m = 0.5;
  double vertical_bias_sigma_m = 1.0;
  double position_bias_tau_s = 60.0;
  double velocity_sigma = 0.02;  // m/s per axis
  double attitude_sigma_deg = 0.02;
  double attitude_bias_sigma_deg = 0.2;
  double heading_bias_sigma_deg = 0.5;
  double attitude_bias_tau_s = 30.0;
  double rate_sigma_deg_s = 0.1;
  double dropout_every_s = 0.0;  // 0: no outages
  double dropout_s = 5.0;
  double dropout_start_s = 0.0;
  double dropout_drift_mps = 0.3;
  Status Validate() const;
};
const char* NavigationModelName(NavigationOptions::Model model);

class Navigation {
 public:
  // `step`: the physics step (Update is called once per step, in order).
  Navigation(const NavigationOptions& options, std::uint64_t seed, std::string_view vehicle,
             Tick step);
  // The estimate at `now` from the vehicle's true state at `now`.
  VehicleState Update(Tick now, const VehicleState& truth);
  // True while a GNSS outage covers `now`.
  bool InOutage(Tick now) const;

 private:
  void Propagate();
  void Fix(Tick now);

  NavigationOptions opt_;
  Rng rng_;
  Tick step_, fix_period_, latency_;
  std::deque<VehicleState> history_;  // the last latency / step true states

  Tick last_fix_ = -1;
  Vec3 bias_p_ = Vec3::Zero(), noise_p_ = Vec3::Zero(), noise_v_ = Vec3::Zero();
  Vec3 bias_att_ = Vec3::Zero(), noise_att_ = Vec3::Zero();
  Vec3 bias_p_rate_ = Vec3::Zero(), bias_att_rate_ = Vec3::Zero();  // the biases' derivatives
  Vec3 drift_p_ = Vec3::Zero(), drift_v_ = Vec3::Zero();
  bool was_out_ = false;
};

}  // namespace uavtb::sim
