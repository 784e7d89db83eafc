// Landing controller: flies a hovering vehicle to touchdown on the spot the
// landing-spot pipeline chooses (perception/landing/), from its estimates
// and the vehicle's navigation alone. A state machine:
//
//   HOVER_EVAL  hold the hover point until, after `min_eval_s`, the
//               pipeline's spot has been accepted for `accept_frames`
//               consecutive estimates within `stable_m` of each other; that
//               spot is committed.
//               Nothing within `search_after_s`: SEARCH.
//   TRANSLATE   fly level to above the spot (at most `translate_speed`),
//               still watching it; arrived within `arrive_m`: DESCEND.
//   DESCEND     sink at `descend_speed` over the spot. An obstacle within
//               `abort_radius_m` of it (the pipeline's clearance at the
//               committed spot, re-projected) in `abort_frames`
//               consecutive estimates aborts: RELOCATE.
//   RELOCATE    below `relocate_below_m`, climb `relocate_climb_m`; then
//               HOVER_EVAL for the next spot, with a new search_after_s
//               (spots within abort_radius_m of an aborted one are not
//               taken again).
//   COMMIT      below `commit_height_m`: sink on, no more aborts (the
//               camera sees too little of the ground to judge).
//   TOUCHDOWN   at `touchdown_height_m`, or when the vehicle has stopped
//               sinking (|v_z| below `landed_speed` for `landed_s` while
//               commanded down: the land detector, since a navigation
//               height can be off by a metre or more): the command holds
//               it down at `forced_speed`; final.
//   SEARCH      a square spiral of `search_legs` legs, the n-th of
//               ceil(n / 2) `search_leg_m`, flown at translate_speed while
//               the pipeline keeps evaluating: an accepted, stable spot
//               goes to TRANSLATE. After the last leg: FORCED.
//   FORCED      the paper's fallback: sink at `forced_speed` over the best
//               spot seen so far (largest clearance; the hover point when
//               none), so that people below have time to clear; touches
//               down as TOUCHDOWN with `forced` set.
//
// Heights are above the ground plane at `ground_height_m` (world z), from
// the navigation estimate. Horizontal motion is a proportional approach
// (`kp`) to the current goal, saturated; yaw is held. Pure: the state is
// the caller's (STYLE.md, the Drake habit).
#pragma once

#include <vector>

#include "uavtb/control/formation_controller.h"
#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/perception/messages.h"

namespace uavtb::control {

// kSpotSelection: the state machine above. kStraightDown: the baseline
// that ignores the camera: after min_eval_s it commits to the point below
// and descends without aborts.
enum class LandingPolicy { kSpotSelection, kStraightDown };
const char* LandingPolicyName(LandingPolicy policy);  // "spot_selection", "straight_down"

struct LandingOptions {
  LandingPolicy policy = LandingPolicy::kSpotSelection;
  // HOVER_EVAL counts no estimate before this long (chosen: 4 / alpha
  // frames at 10 Hz: the background settles in 1 / alpha, and structure
  // needs the wander's parallax of a few seconds more to show).
  double min_eval_s = 4.0;
  int accept_frames = 5;         // N consecutive accepted estimates (chosen)
  double stable_m = 1.0;         // ... whose ground points agree within this (chosen)
  double search_after_s = 20.0;  // T_search (chosen)
  double translate_speed = 2.0;  // m/s (issue: <= 2)
  double arrive_m = 0.5;         // horizontal distance that ends TRANSLATE
  double descend_speed = 0.7;    // m/s
  double abort_radius_m = 2.0;   // r_abort
  int abort_frames = 3;
  double relocate_below_m = 8.0;
  double relocate_climb_m = 5.0;
  double commit_height_m = 1.5;
  double touchdown_height_m = 0.15;
  double landed_speed = 0.15;  // m/s (chosen)
  double landed_s = 1.0;       // s (chosen)
  int search_legs = 8;         // K
  double search_leg_m = 20.0;  // one camera footprint at the hover height (chosen)
  double forced_speed = 0.3;   // m/s
  // HOVER_EVAL flies a slow circle of this radius about the hover point at
  // wander_speed (0: holds the point). Only the camera's translation shows
  // 3-D structure as parallax, and a position-holding autopilot barely
  // moves: gusts of 1 m/s give a 3 m structure 0.1-0.2 px over 1/alpha
  // frames from 30 m, this circle about 2.3 px (chosen; docs/landing.md).
  double wander_radius_m = 3.0;
  double wander_speed = 1.5;  // m/s
  double kp = 0.8;            // 1/s, horizontal (and climb) position gain
  double ground_height_m = 0.0;
  Status Validate() const;
};

enum class LandingMode {
  kHoverEval,
  kTranslate,
  kDescend,
  kRelocate,
  kCommit,
  kTouchdown,
  kSearch,
  kForced,
};
const char* LandingModeName(LandingMode mode);

struct LandingInput {
  Tick now = 0;
  perception::LandingSpotEstimate spot;  // latest available (zero-order hold)
  VehicleState ego;                      // navigation estimate
};

struct LandingCommand {
  Tick stamp = 0;
  Vec3 v_world = Vec3::Zero();
  double yaw_rad = 0;
  LandingMode mode = LandingMode::kHoverEval;
  bool has_target = false;  // a committed spot (the pipeline's expected target)
  Vec3 target_world = Vec3::Zero();
};

struct LandingState {
  bool started = false;
  LandingMode mode = LandingMode::kHoverEval;
  Tick mode_since = 0;
  Vec3 hover_point = Vec3::Zero();  // where HOVER_EVAL holds (world)
  double yaw_rad = 0;               // held
  Tick last_stamp = -1;             // the last estimate counted
  int accepted_run = 0;
  Vec3 run_first = Vec3::Zero();  // first spot of the accepted run
  int blocked_run = 0;
  bool has_target = false;
  Vec3 target = Vec3::Zero();
  std::vector<Vec3> rejected;  // aborted spots
  double relocate_to_z = 0;
  Tick eval_since = 0;  // HOVER_EVAL's search clock (restarted by a relocation)
  int search_leg = 0;   // legs completed
  Vec3 leg_goal = Vec3::Zero();
  bool has_best = false;
  Vec3 best = Vec3::Zero();
  double best_clearance_m = 0;
  bool forced = false;    // touched down through FORCED
  Tick still_since = -1;  // COMMIT/FORCED: since when it stopped sinking; -1 sinking
};

LandingCommand ComputeLanding(const LandingOptions& options, const LandingInput& input,
                              LandingState& state);

}  // namespace uavtb::control
