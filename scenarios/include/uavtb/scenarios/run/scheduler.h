// Multi-rate scheduling on the integer microsecond tick (ARCHITECTURE.md,
// Clock and rates). Every stage declares a period; the builder rounds it to a
// multiple of the physics step and reports the rounding. A stage fires on the
// ticks that are multiples of its period. Outputs with a declared latency go
// through a DelayLine: a value measured at `stamp` becomes visible at
// `available`, and readers get the newest visible value (zero-order hold).
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"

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

class Scheduler {
 public:
  explicit Scheduler(Tick physics_step) : step_(physics_step) {}

  // Registers a periodic stage; returns its id. `period` must be a multiple
  // of the physics step (use RoundPeriod).
  int Add(std::string name, Tick period);
  bool Due(int id, Tick now) const { return now % stages_[id].period == 0; }

  Tick physics_step() const { return step_; }
  Tick period(int id) const { return stages_[id].period; }
  const std::string& name(int id) const { return stages_[id].name; }
  int size() const { return static_cast<int>(stages_.size()); }

 private:
  struct Stage {
    std::string name;
    Tick period;
  };
  Tick step_;
  std::vector<Stage> stages_;
};

// Values become visible at their `available` tick, in order; Latest(now)
// returns the newest value visible at `now` (zero-order hold) or nullopt.
template <class T>
class DelayLine {
 public:
  void Push(Tick available, T value) { pending_.push_back({available, std::move(value)}); }
  const T* Latest(Tick now) {
    while (!pending_.empty() && pending_.front().available <= now) {
      current_ = std::move(pending_.front().value);
      pending_.pop_front();
    }
    return current_ ? &*current_ : nullptr;
  }

 private:
  struct Item {
    Tick available;
    T value;
  };
  std::deque<Item> pending_;
  std::optional<T> current_;
};

}  // namespace uavtb::scenarios
