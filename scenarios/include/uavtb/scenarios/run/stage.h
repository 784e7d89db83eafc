// A stage of the closed loop (docs/design.md, Stages and messages): a camera
// rig, a perception pipeline, a controller, a gimbal, a radio link, an
// autopilot, the physics, or an observer that records and measures. A stage
// has a name, a period (a multiple of the physics step) and a phase; it
// declares the channels it reads and writes in Connect, and fires on the
// ticks that are multiples of its period, in the order the builder listed
// the stages. Stages talk only through the bus; the World is reached only by
// the stages that sense or act on it (camera rigs, navigation, gimbals,
// autopilots, physics, events) and by observers, which see ground truth for
// labels and metrics and feed nothing back.
#pragma once

#include <string>

#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"
#include "uavtb/scenarios/run/bus.h"
#include "uavtb/scenarios/run/stage_timer.h"

namespace uavtb::scenarios {

class Stage {
 public:
  // kLoop: sensing, perception, control and observers, before the run's end
  // is checked at a tick; kAdvance: what moves the world to the next tick
  // (autopilots, physics), skipped at the last tick.
  enum class Phase { kLoop, kAdvance };

  Stage(std::string name, std::string timing_group, Tick period, Phase phase = Phase::kLoop)
      : name_(std::move(name)),
        timing_group_(std::move(timing_group)),
        period_(period),
        phase_(phase) {}
  virtual ~Stage() = default;
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

  // "camera follower/nose", "formation follower": in errors and wiring lists.
  const std::string& name() const { return name_; }
  // The timing.json bucket its wall time goes to ("render", "perception" ...).
  const std::string& timing_group() const { return timing_group_; }
  Tick period() const { return period_; }
  Phase phase() const { return phase_; }

  // Declares inputs and outputs; called once, before the first tick.
  virtual void Connect(Wiring& wiring) = 0;
  // One firing at `now`. An error ends the run (it is reported as internal).
  virtual Status Step(Tick now, StageTimer& timer) = 0;

 private:
  std::string name_, timing_group_;
  Tick period_;
  Phase phase_;
};

}  // namespace uavtb::scenarios
