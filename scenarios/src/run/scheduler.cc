#include "uavtb/scenarios/run/scheduler.h"

#include <algorithm>
#include <cmath>

namespace uavtb::scenarios {

RoundedPeriod RoundPeriod(double rate_hz, Tick step) {
  RoundedPeriod r;
  r.requested_hz = rate_hz;
  const double period_us = 1e6 / rate_hz;
  const Tick steps = std::max<Tick>(1, std::llround(period_us / static_cast<double>(step)));
  r.period = steps * step;
  r.actual_hz = 1e6 / static_cast<double>(r.period);
  return r;
}

Tick RoundLatency(double latency_ms, Tick step) {
  return std::llround(latency_ms * 1e3 / static_cast<double>(step)) * step;
}

int Scheduler::Add(std::string name, Tick period) {
  stages_.push_back({std::move(name), period});
  return static_cast<int>(stages_.size()) - 1;
}

}  // namespace uavtb::scenarios
