#include "uavtb/sim/wind.h"

#include <cmath>

namespace uavtb::sim {

Status WindOptions::Validate() const {
  if (!(gust_sigma_xy >= 0) || !(gust_sigma_z >= 0))
    return Status::Error("gust sigma must be >= 0");
  if (!(gust_tau_s > 0)) return Status::Error("gust_tau_s must be > 0");
  if (!mean_world.allFinite()) return Status::Error("mean wind must be finite");
  return Status::Ok();
}

WindModel::WindModel(const WindOptions& options, std::uint64_t seed)
    : opt_(options), rng_(seed, "sim.wind") {
  // Start from the stationary distribution, so there is no warm-up transient.
  gust_ = Vec3(rng_.Normal(0, opt_.gust_sigma_xy), rng_.Normal(0, opt_.gust_sigma_xy),
               rng_.Normal(0, opt_.gust_sigma_z));
  wind_ = opt_.mean_world + gust_;
}

Vec3 WindModel::Step(double dt) {
  const double a = std::exp(-dt / opt_.gust_tau_s);
  const double b = std::sqrt(1.0 - a * a);
  gust_.x() = a * gust_.x() + b * rng_.Normal(0, opt_.gust_sigma_xy);
  gust_.y() = a * gust_.y() + b * rng_.Normal(0, opt_.gust_sigma_xy);
  gust_.z() = a * gust_.z() + b * rng_.Normal(0, opt_.gust_sigma_z);
  wind_ = opt_.mean_world + gust_;
  return wind_;
}

}  // namespace uavtb::sim
