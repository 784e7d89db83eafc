// Wind: a mean wind plus gusts, each axis a first-order Gauss-Markov process
// (the discrete form of the Dryden model's low-order approximation):
//   g[k+1] = a g[k] + sqrt(1 - a^2) sigma n[k],  a = exp(-dt / tau),
// so the gust is stationary with standard deviation sigma and correlation
// time tau. Draws come from the named stream Rng(seed, "sim.wind").
// Vehicles feel it through their drag, which acts on the air-relative velocity.
#pragma once

#include "uavtb/core/rng.h"
#include "uavtb/core/status.h"
#include "uavtb/core/types.h"

namespace uavtb::sim {

struct WindOptions {
  Vec3 mean_world = Vec3::Zero();  // m/s
  double gust_sigma_xy = 0.5;      // m/s, horizontal gust standard deviation
  double gust_sigma_z = 0.2;       // m/s, vertical
  double gust_tau_s = 3.0;         // correlation time
  Status Validate() const;
};

class WindModel {
 public:
  WindModel(const WindOptions& options, std::uint64_t seed);
  // Advances by dt seconds and returns the wind velocity (world frame).
  Vec3 Step(double dt);
  const Vec3& current() const { return wind_; }

 private:
  WindOptions opt_;
  Rng rng_;
  Vec3 gust_ = Vec3::Zero();
  Vec3 wind_ = Vec3::Zero();
};

}  // namespace uavtb::sim
