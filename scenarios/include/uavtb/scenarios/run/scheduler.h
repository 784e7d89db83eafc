// Multi-rate scheduling on the integer microsecond tick (ARCHITECTURE.md,
// Clock and rates). Every stage declares a period; the builder rounds it to a
// multiple of the physics step and reports the rounding. A stage fires on the
// ticks that are multiples of its period (RunStages). Outputs with a declared
// latency go through a DelayLine: a value measured at `stamp` becomes
// visible at `available`, and readers get the newest visible value
// (zero-order hold).
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"
#include "uavtb/scenarios/run/stage.h"

namespace uavtb::scenarios {

struct RoundedPeriod {
  Tick period = 0;  // a positive multiple of the physics step
  double requested_hz = 0;
  double actual_hz = 0;
};

// Rounds 1/rate_hz to the nearest multiple of `step` (at least one step).
RoundedPeriod RoundPeriod(double rate_hz, Tick step);
// Rounds a latency to the nearest multiple of `step` (zero allowed).
Tick RoundLatency(double latency_ms, Tick step);

// Fires the stages at ticks t = 0, step, 2 step, ...: at each tick every
// stage whose period divides t, in list order; the loop phase first, then,
// unless t >= end or `stop` is set, the advance phase (which moves the world
// to t + step), then `after_tick(t)`. Returns the first stage error. Stages
// with a timing group are timed into `timer` under it.
Status RunStages(const std::vector<std::unique_ptr<Stage>>& stages, Tick step, Tick end,
                 const bool& stop, StageTimer& timer,
                 const std::function<void(Tick)>& after_tick = {});

}  // namespace uavtb::scenarios
