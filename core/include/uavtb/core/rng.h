// Named, seeded random streams (ARCHITECTURE.md, Determinism).
//
// Every consumer draws from its own stream derived from (seed, stage, instance),
// e.g. Rng(seed, "inject.noise", "follower/nose"). The generator is xoshiro256**
// seeded through SplitMix64 from a 64-bit FNV-1a hash of the names, and the
// distributions are implemented here (not std::*_distribution, whose output is
// implementation-defined), so a stream's values are the same on every platform.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace uavtb {

class Rng {
 public:
  Rng(std::uint64_t seed, std::string_view stage, std::string_view instance = {});

  std::uint64_t NextU64();
  double Uniform();                                           // [0, 1)
  double Uniform(double lo, double hi);                       // [lo, hi)
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);  // [lo, hi] inclusive
  double Normal(double mean = 0.0, double stddev = 1.0);
  bool Bernoulli(double p);
  // Poisson-distributed count with the given finite mean (0 for mean <= 0): Knuth's
  // multiplication method below mean 30, else PTRS, the transformed rejection
  // with squeeze of Hoermann (1993), "The transformed rejection method for
  // generating Poisson random variables", Insurance: Math. and Econ. 12.
  std::int64_t Poisson(double mean);

 private:
  std::array<std::uint64_t, 4> s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// 64-bit FNV-1a; exposed for stable ids derived from names.
std::uint64_t HashName(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ULL);

}  // namespace uavtb
