// The leader's radio link: its path updates (the leader's own navigation
// solution) reach the follower over a channel with noise, latency and fades.
// The choice between them and the camera (leader_select.h) is separate.
//
// The radio carries the leader's own navigation solution (what its GNSS/INS
// reports: position, velocity, course) at rate_hz, each message reaching the
// follower latency_ms later. Its error is a first-order Gauss-Markov bias
// per axis (sigma bias_sigma_m, correlation time bias_tau_s: the slowly
// wandering relative error of two GNSS receivers) plus white noise per
// message, and velocity noise. Scheduled dropouts (the link's fades) lose
// every message for dropout_s out of every dropout_every_s; a loss event
// (the scenario's radio_loss) loses them for its whole interval. A received
// message is a leader estimate: tracked while it is younger than fresh_s,
// coasting up to coast_s, lost after that (the controller's declared lost
// behaviour then applies, as for a lost camera track).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "uavtb/core/rng.h"
#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"

namespace uavtb::control {

struct RadioOptions {
  double rate_hz = 5.0;
  double latency_ms = 100.0;
  double position_sigma_m = 0.2;  // white, per axis and message
  double bias_sigma_m = 0.5;      // Gauss-Markov, per axis
  double bias_tau_s = 30.0;
  double velocity_sigma = 0.1;  // m/s, white, per axis
  // Scheduled fades: from dropout_start_s on, the link is down for
  // dropout_s of every dropout_every_s (0: none).
  double dropout_every_s = 0.0;
  double dropout_s = 1.0;
  double dropout_start_s = 0.0;
  double fresh_s = 0.5;
  double coast_s = 2.0;
  Status Validate() const;
};

struct RadioMessage {
  Tick stamp = 0;  // when the leader measured it
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
  double heading_rad = 0.0;  // course of v_world (the reported yaw below 1 m/s)
};

// The sender's side of one leader-to-follower link. Draws from
// Rng(seed, "radio", instance) only, one draw sequence per sent message.
class RadioLink {
 public:
  RadioLink(const RadioOptions& options, std::uint64_t seed, std::string_view instance);
  // True while a scheduled dropout covers `now`.
  bool InDropout(Tick now) const;
  // The message the leader sends at `now` from its navigation state.
  RadioMessage Send(Tick now, const VehicleState& leader_navigation);

 private:
  RadioOptions opt_;
  Rng rng_;
  Vec3 bias_ = Vec3::Zero();
  Tick last_send_ = -1;
};

// A received message as the controller's leader estimate at `now`.
perception::LeaderEstimate RadioEstimate(const RadioOptions& options, const RadioMessage& message,
                                         Tick now);

}  // namespace uavtb::control
