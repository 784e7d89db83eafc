#include "uavtb/sim/navigation.h"

#include <cmath>
#include <tuple>

#include "uavtb/core/frames.h"

namespace uavtb::sim {

Status NavigationOptions::Validate() const {
  if (model == Model::kTruth) return Status::Ok();
  for (const auto& [name, value, positive] :
       {std::tuple{"rate_hz", rate_hz, true},
        {"latency_ms", latency_ms, false},
        {"position_sigma_m", position_sigma_m, false},
        {"vertical_sigma_m", vertical_sigma_m, false},
        {"position_bias_sigma_m", position_bias_sigma_m, false},
        {"vertical_bias_sigma_m", vertical_bias_sigma_m, false},
        {"position_bias_tau_s", position_bias_tau_s, true},
        {"velocity_sigma", velocity_sigma, false},
        {"attitude_sigma_deg", attitude_sigma_deg, false},
        {"attitude_bias_sigma_deg", attitude_bias_sigma_deg, false},
        {"heading_bias_sigma_deg", heading_bias_sigma_deg, false},
        {"attitude_bias_tau_s", attitude_bias_tau_s, true},
        {"rate_sigma_deg_s", rate_sigma_deg_s, false},
        {"dropout_every_s", dropout_every_s, false},
        {"dropout_s", dropout_s, false},
        {"dropout_start_s", dropout_start_s, false},
        {"dropout_drift_mps", dropout_drift_mps, false}}) {
    const bool ok = std::isfinite(value) && (positive ? value > 0 : value >= 0);
    if (!ok) {
      return Status::Error(std::string("navigation: ") + name + " must be " +
                           (positive ? "> 0" : ">= 0") + ", got " + FormatNumber(value));
    }
  }
  if (dropout_every_s > 0 && dropout_s >= dropout_every_s) {
    return Status::Error("navigation: dropout_s (" + FormatNumber(dropout_s) +
                         ") must be < dropout_every_s (" + FormatNumber(dropout_every_s) + ")");
  }
  return Status::Ok();
}

namespace {

// The biases' deviations per axis (x, y, z; roll, pitch, heading).
Vec3 PositionBiasSigma(const NavigationOptions& o) {
  return Vec3(o.position_bias_sigma_m, o.position_bias_sigma_m, o.vertical_bias_sigma_m);
}
Vec3 AttitudeBiasSigmaRad(const NavigationOptions& o) {
  return DegToRad(1.0) *
         Vec3(o.attitude_bias_sigma_deg, o.attitude_bias_sigma_deg, o.heading_bias_sigma_deg);
}

}  // namespace

const char* NavigationModelName(NavigationOptions::Model model) {
  return model == NavigationOptions::Model::kTruth ? "truth" : "gnss_ins";
}

Navigation::Navigation(const NavigationOptions& options, std::uint64_t seed,
                       std::string_view vehicle, Tick step)
    : opt_(options),
      rng_(seed, "nav", vehicle),
      step_(step),
      fix_period_(std::max<Tick>(step, static_cast<Tick>(std::llround(1e6 / options.rate_hz)))),
      latency_(static_cast<Tick>(std::llround(options.latency_ms * 1e3 / step)) * step) {
  if (opt_.model == NavigationOptions::Model::kTruth) return;
  // The biases start from their stationary distribution: b ~ N(0, sigma),
  // b' ~ N(0, sigma / tau), independent.
  const Vec3 bias_sigma = PositionBiasSigma(opt_), att_sigma = AttitudeBiasSigmaRad(opt_);
  for (int i = 0; i < 3; ++i) {
    bias_p_[i] = rng_.Normal(0.0, bias_sigma[i]);
    bias_p_rate_[i] = rng_.Normal(0.0, bias_sigma[i] / opt_.position_bias_tau_s);
  }
  for (int i = 0; i < 3; ++i) {
    bias_att_[i] = rng_.Normal(0.0, att_sigma[i]);
    bias_att_rate_[i] = rng_.Normal(0.0, att_sigma[i] / opt_.attitude_bias_tau_s);
  }
}

bool Navigation::InOutage(Tick now) const {
  if (opt_.dropout_every_s <= 0) return false;
  const double t = ToSeconds(now) - opt_.dropout_start_s;
  if (t < 0) return false;
  return std::fmod(t, opt_.dropout_every_s) < opt_.dropout_s;
}

namespace {

// One step of a critically damped second-order Gauss-Markov process,
//   b'' + 2 w b' + w^2 b = sqrt(q) n(t),  w = 1 / tau,  q = 4 w^3 sigma^2,
// whose stationary deviation is sigma (and its derivative's sigma w);
// semi-implicit Euler, dt << tau.
void SecondOrderStep(double& b, double& rate, double sigma, double tau, double dt, double n) {
  const double w = 1.0 / tau;
  rate += (-2 * w * rate - w * w * b) * dt + std::sqrt(4 * w * w * w * sigma * sigma * dt) * n;
  b += rate * dt;
}

}  // namespace

// One physics step of the biases.
void Navigation::Propagate() {
  const double dt = ToSeconds(step_);
  const Vec3 bias_sigma = PositionBiasSigma(opt_), att_sigma = AttitudeBiasSigmaRad(opt_);
  for (int i = 0; i < 3; ++i) {
    SecondOrderStep(bias_p_[i], bias_p_rate_[i], bias_sigma[i], opt_.position_bias_tau_s, dt,
                    rng_.Normal());
  }
  for (int i = 0; i < 3; ++i) {
    SecondOrderStep(bias_att_[i], bias_att_rate_[i], att_sigma[i], opt_.attitude_bias_tau_s, dt,
                    rng_.Normal());
  }
  if (was_out_) drift_p_ += drift_v_ * dt;
}

// A new solution: its white errors, and the start or end of an outage.
void Navigation::Fix(Tick now) {
  const Vec3 white_p(opt_.position_sigma_m, opt_.position_sigma_m, opt_.vertical_sigma_m);
  for (int i = 0; i < 3; ++i) noise_p_[i] = rng_.Normal(0.0, white_p[i]);
  for (int i = 0; i < 3; ++i) noise_v_[i] = rng_.Normal(0.0, opt_.velocity_sigma);
  for (int i = 0; i < 3; ++i) noise_att_[i] = DegToRad(rng_.Normal(0.0, opt_.attitude_sigma_deg));
  const bool out = InOutage(now);
  if (out && !was_out_) {
    drift_v_ = Vec3(rng_.Normal(0.0, opt_.dropout_drift_mps),
                    rng_.Normal(0.0, opt_.dropout_drift_mps), 0.0);
  }
  if (!out) drift_p_.setZero();
  was_out_ = out;
}

VehicleState Navigation::Update(Tick now, const VehicleState& truth) {
  if (opt_.model == NavigationOptions::Model::kTruth) return truth;
  history_.push_back(truth);
  while (static_cast<Tick>(history_.size() - 1) * step_ > latency_) history_.pop_front();
  const VehicleState& seen = history_.front();  // the state `latency` ago (or the first)
  if (last_fix_ >= 0) Propagate();
  if (last_fix_ < 0 || now - last_fix_ >= fix_period_) {
    Fix(now);
    last_fix_ = now;
  }
  VehicleState est = seen;
  est.stamp = now;
  est.p_world = seen.p_world + bias_p_ + noise_p_ + drift_p_;
  est.v_world = seen.v_world + noise_v_ + (was_out_ ? drift_v_ : Vec3::Zero());
  const Vec3 err = bias_att_ + noise_att_;
  est.q_world_body =
      (Eigen::AngleAxisd(err.z(), Vec3::UnitZ()) * seen.q_world_body *
       Eigen::AngleAxisd(err.x(), Vec3::UnitX()) * Eigen::AngleAxisd(err.y(), Vec3::UnitY()))
          .normalized();
  const double rate_sigma = DegToRad(opt_.rate_sigma_deg_s);
  for (int i = 0; i < 3; ++i) est.w_body[i] = seen.w_body[i] + rng_.Normal(0.0, rate_sigma);
  return est;
}

}  // namespace uavtb::sim
