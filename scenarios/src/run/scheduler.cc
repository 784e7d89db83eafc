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

Status RunStages(const std::vector<std::unique_ptr<Stage>>& stages, Tick step, Tick end,
                 const bool& stop, StageTimer& timer, const std::function<void(Tick)>& after_tick) {
  for (Tick t = 0;; t += step) {
    bool advancing = false;
    for (const auto& stage : stages) {
      if (stage->phase() == Stage::Phase::kAdvance && !advancing) {
        if (t >= end || stop) return Status::Ok();
        advancing = true;
      }
      if (t % stage->period() != 0) continue;
      Status st = Status::Ok();
      if (stage->timing_group().empty()) {
        st = stage->Step(t, timer);
      } else {
        StageTimer::Scope scope(timer, stage->timing_group());
        st = stage->Step(t, timer);
      }
      if (!st.ok()) return st;
    }
    if (!advancing && (t >= end || stop)) return Status::Ok();
    if (after_tick) after_tick(t);
  }
}

}  // namespace uavtb::scenarios
