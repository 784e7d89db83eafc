// The leader radio link model (see the header).
#include "uavtb/control/radio_link.h"

#include <cmath>
#include <string>
#include <tuple>

#include "uavtb/core/frames.h"

namespace uavtb::control {

using perception::LeaderEstimate;
using perception::TrackState;

Status RadioOptions::Validate() const {
  for (const auto& [name, value, positive] : {std::tuple{"rate_hz", rate_hz, true},
                                              {"latency_ms", latency_ms, false},
                                              {"position_sigma_m", position_sigma_m, false},
                                              {"bias_sigma_m", bias_sigma_m, false},
                                              {"bias_tau_s", bias_tau_s, true},
                                              {"velocity_sigma", velocity_sigma, false},
                                              {"dropout_every_s", dropout_every_s, false},
                                              {"dropout_s", dropout_s, false},
                                              {"dropout_start_s", dropout_start_s, false},
                                              {"fresh_s", fresh_s, true},
                                              {"coast_s", coast_s, false}}) {
    const bool ok = std::isfinite(value) && (positive ? value > 0 : value >= 0);
    if (!ok) {
      return Status::Error(std::string("radio: ") + name + " must be " +
                           (positive ? "> 0" : ">= 0") + ", got " + FormatNumber(value));
    }
  }
  if (dropout_every_s > 0 && dropout_s >= dropout_every_s) {
    return Status::Error("radio: dropout_s (" + FormatNumber(dropout_s) +
                         ") must be < dropout_every_s (" + FormatNumber(dropout_every_s) + ")");
  }
  if (coast_s < fresh_s) {
    return Status::Error("radio: coast_s (" + FormatNumber(coast_s) + ") must be >= fresh_s (" +
                         FormatNumber(fresh_s) + ")");
  }
  return Status::Ok();
}

RadioLink::RadioLink(const RadioOptions& options, std::uint64_t seed, std::string_view instance)
    : opt_(options), rng_(seed, "radio", instance) {
  for (int i = 0; i < 3; ++i) bias_[i] = rng_.Normal(0.0, opt_.bias_sigma_m);
}

bool RadioLink::InDropout(Tick now) const {
  if (opt_.dropout_every_s <= 0) return false;
  const double t = ToSeconds(now) - opt_.dropout_start_s;
  return t >= 0 && std::fmod(t, opt_.dropout_every_s) < opt_.dropout_s;
}

RadioMessage RadioLink::Send(Tick now, const VehicleState& nav) {
  // The bias evolves between messages, exactly discretised:
  // b' = a b + sigma sqrt(1 - a^2) n, a = exp(-dt / tau).
  if (last_send_ >= 0) {
    const double a = std::exp(-ToSeconds(now - last_send_) / opt_.bias_tau_s);
    for (int i = 0; i < 3; ++i) {
      bias_[i] = a * bias_[i] + opt_.bias_sigma_m * std::sqrt(1 - a * a) * rng_.Normal();
    }
  }
  last_send_ = now;
  RadioMessage m;
  m.stamp = now;
  for (int i = 0; i < 3; ++i) {
    m.p_world[i] = nav.p_world[i] + bias_[i] + rng_.Normal(0.0, opt_.position_sigma_m);
    m.v_world[i] = nav.v_world[i] + rng_.Normal(0.0, opt_.velocity_sigma);
  }
  constexpr double kMinCourseSpeed = 1.0;  // m/s
  m.heading_rad = m.v_world.head<2>().norm() >= kMinCourseSpeed
                      ? std::atan2(m.v_world.y(), m.v_world.x())
                      : YawOf(nav.q_world_body);
  return m;
}

LeaderEstimate RadioEstimate(const RadioOptions& o, const RadioMessage& m, Tick now) {
  LeaderEstimate e;
  e.stamp = m.stamp;
  e.available = now;
  const Tick age = now - m.stamp;
  e.state = age <= FromSeconds(o.fresh_s)   ? TrackState::kTracked
            : age <= FromSeconds(o.coast_s) ? TrackState::kCoasting
                                            : TrackState::kLost;
  e.has_measurement = e.state == TrackState::kTracked;
  e.p_world = m.p_world;
  e.v_world = m.v_world;
  e.heading_rad = m.heading_rad;
  return e;
}

}  // namespace uavtb::control
