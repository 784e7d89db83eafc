// Simulation time: an integer count of microseconds since the start of a run.
#pragma once

#include <cmath>
#include <cstdint>

namespace uavtb {

using Tick = std::int64_t;  // microseconds

inline constexpr Tick kTicksPerSecond = 1'000'000;
inline constexpr Tick kTicksPerMs = 1'000;

inline constexpr double ToSeconds(Tick t) { return static_cast<double>(t) * 1e-6; }
inline Tick FromSeconds(double s) { return static_cast<Tick>(std::llround(s * 1e6)); }
inline Tick FromMs(double ms) { return static_cast<Tick>(std::llround(ms * 1e3)); }

}  // namespace uavtb
