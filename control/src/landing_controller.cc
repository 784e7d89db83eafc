// The landing state machine (control/landing_controller.h).
#include "uavtb/control/landing_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "uavtb/core/frames.h"

namespace uavtb::control {
namespace {

double Height(const LandingOptions& o, const VehicleState& ego) {
  return ego.p_world.z() - o.ground_height_m;
}

double Horizontal(const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

// Proportional approach to `goal` in the plane, saturated at `speed`.
Vec3 Approach(const LandingOptions& o, const VehicleState& ego, const Vec3& goal, double speed) {
  Vec3 v(o.kp * (goal.x() - ego.p_world.x()), o.kp * (goal.y() - ego.p_world.y()), 0.0);
  const double n = v.norm();
  if (n > speed) v *= speed / n;
  return v;
}

// The hover evaluation's circle (not for straight_down, which holds): the
// point on it at time `since` into HOVER_EVAL, flown with its tangential
// velocity as feed-forward. It starts
// at the hover point and reaches the circle within its first quarter turn
// (the centre sits wander_radius_m off, in -y).
Vec3 Wander(const LandingOptions& o, const VehicleState& ego, const Vec3& hover_point, Tick since) {
  if (o.policy == LandingPolicy::kStraightDown || o.wander_speed <= 0 || o.wander_radius_m <= 0) {
    return Approach(o, ego, hover_point, o.translate_speed);
  }
  const double omega = o.wander_speed / o.wander_radius_m;
  const double phase = omega * ToSeconds(since);
  const Vec3 centre = hover_point - Vec3(0, o.wander_radius_m, 0);
  const Vec3 goal = centre + o.wander_radius_m * Vec3(std::sin(phase), std::cos(phase), 0);
  const Vec3 feed = o.wander_speed * Vec3(std::cos(phase), -std::sin(phase), 0);
  Vec3 v = feed + Approach(o, ego, goal, o.translate_speed);
  const double n = v.norm();
  if (n > o.translate_speed) v *= o.translate_speed / n;
  return v;
}

double Climb(const LandingOptions& o, double z, double to_z, double speed) {
  return std::clamp(o.kp * (to_z - z), -speed, speed);
}

void Enter(LandingState& s, LandingMode mode, Tick now) {
  s.mode = mode;
  s.mode_since = now;
  s.still_since = -1;
  s.accepted_run = 0;
  s.blocked_run = 0;
}

bool Rejected(const LandingOptions& o, const LandingState& s, const Vec3& p) {
  return std::any_of(s.rejected.begin(), s.rejected.end(),
                     [&](const Vec3& r) { return Horizontal(r, p) < o.abort_radius_m; });
}

// Counts one new estimate towards an accepted, stable run; true once the
// run is long enough (its spot becomes the target).
bool CountAccepted(const LandingOptions& o, LandingState& s,
                   const perception::LandingSpotEstimate& e) {
  if (!e.found || !e.accepted || Rejected(o, s, e.spot_world)) {
    s.accepted_run = 0;
    return false;
  }
  if (s.accepted_run == 0 || Horizontal(e.spot_world, s.run_first) > o.stable_m) {
    s.accepted_run = 1;
    s.run_first = e.spot_world;
  } else {
    ++s.accepted_run;
  }
  return s.accepted_run >= o.accept_frames;
}

void Commit(LandingState& s, const Vec3& spot, Tick now) {
  s.has_target = true;
  s.target = spot;
  Enter(s, LandingMode::kTranslate, now);
}

// The n-th (0-based) leg's goal of the square spiral about `centre`: legs
// of 1, 1, 2, 2, 3, 3, ... units, turning left: east, north, west, south.
Vec3 SpiralCorner(const LandingOptions& o, const Vec3& centre, int legs_done) {
  Vec3 p = centre;
  static const double kDx[] = {1, 0, -1, 0}, kDy[] = {0, 1, 0, -1};
  for (int n = 0; n <= legs_done; ++n) {
    const double len = o.search_leg_m * std::ceil((n + 1) / 2.0);
    p.x() += kDx[n % 4] * len;
    p.y() += kDy[n % 4] * len;
  }
  return p;
}

}  // namespace

const char* LandingPolicyName(LandingPolicy policy) {
  return policy == LandingPolicy::kStraightDown ? "straight_down" : "spot_selection";
}

const char* LandingModeName(LandingMode mode) {
  switch (mode) {
    case LandingMode::kHoverEval:
      return "hover_eval";
    case LandingMode::kTranslate:
      return "translate";
    case LandingMode::kDescend:
      return "descend";
    case LandingMode::kRelocate:
      return "relocate";
    case LandingMode::kCommit:
      return "commit";
    case LandingMode::kTouchdown:
      return "touchdown";
    case LandingMode::kSearch:
      return "search";
    case LandingMode::kForced:
      return "forced";
  }
  return "unknown";
}

Status LandingOptions::Validate() const {
  const struct {
    const char* name;
    double value, lo, hi;
  } checks[] = {
      {"min_eval_s", min_eval_s, 0, 1e4},
      {"accept_frames", static_cast<double>(accept_frames), 1, 1000},
      {"stable_m", stable_m, 0, 1000},
      {"search_after_s", search_after_s, 0, 1e6},
      {"translate_speed", translate_speed, 1e-3, 50},
      {"arrive_m", arrive_m, 1e-3, 100},
      {"descend_speed", descend_speed, 1e-3, 10},
      {"abort_radius_m", abort_radius_m, 0, 1000},
      {"abort_frames", static_cast<double>(abort_frames), 1, 1000},
      {"relocate_below_m", relocate_below_m, 0, 1000},
      {"relocate_climb_m", relocate_climb_m, 0, 1000},
      {"commit_height_m", commit_height_m, 0, 1000},
      {"touchdown_height_m", touchdown_height_m, 0, 100},
      {"landed_speed", landed_speed, 0, 10},
      {"landed_s", landed_s, 0, 100},
      {"search_legs", static_cast<double>(search_legs), 0, 1000},
      {"search_leg_m", search_leg_m, 1e-3, 1e4},
      {"forced_speed", forced_speed, 1e-3, 10},
      {"kp", kp, 1e-3, 100},
      {"wander_radius_m", wander_radius_m, 0, 1000},
      {"wander_speed", wander_speed, 0, 10},
  };
  for (const auto& c : checks) {
    if (!(c.value >= c.lo && c.value <= c.hi)) {
      return Status::Error(std::string("landing: ") + c.name + " must be in [" +
                           FormatNumber(c.lo) + ", " + FormatNumber(c.hi) + "], got " +
                           FormatNumber(c.value));
    }
  }
  if (!(commit_height_m > touchdown_height_m)) {
    return Status::Error("landing: commit_height_m must exceed touchdown_height_m");
  }
  if (!std::isfinite(ground_height_m))
    return Status::Error("landing: ground_height_m must be finite");
  return Status::Ok();
}

LandingCommand ComputeLanding(const LandingOptions& o, const LandingInput& in, LandingState& s) {
  const VehicleState& ego = in.ego;
  if (!s.started) {
    s.started = true;
    s.hover_point = ego.p_world;
    s.yaw_rad = YawOf(ego.q_world_body);
    s.eval_since = in.now;
    Enter(s, LandingMode::kHoverEval, in.now);
  }
  const perception::LandingSpotEstimate& e = in.spot;
  const bool fresh = e.valid && e.stamp != s.last_stamp;
  if (fresh) s.last_stamp = e.stamp;
  if (fresh && e.found && e.clearance_m > s.best_clearance_m && !Rejected(o, s, e.spot_world)) {
    s.has_best = true;
    s.best = e.spot_world;
    s.best_clearance_m = e.clearance_m;
  }
  const double h = Height(o, ego);
  const double search_after = o.search_after_s * static_cast<double>(kTicksPerSecond);

  Vec3 v = Vec3::Zero();
  switch (s.mode) {
    case LandingMode::kHoverEval: {
      const bool settled = static_cast<double>(in.now - s.mode_since) >=
                           o.min_eval_s * static_cast<double>(kTicksPerSecond);
      if (settled && o.policy == LandingPolicy::kStraightDown) {
        Commit(s, Vec3(ego.p_world.x(), ego.p_world.y(), o.ground_height_m), in.now);
        break;
      }
      if (fresh && settled && CountAccepted(o, s, e)) {
        Commit(s, s.run_first, in.now);
        break;
      }
      if (static_cast<double>(in.now - s.eval_since) >= search_after) {
        s.search_leg = 0;
        s.leg_goal = SpiralCorner(o, s.hover_point, 0);
        Enter(s, LandingMode::kSearch, in.now);
        break;
      }
      v = Wander(o, ego, s.hover_point, in.now - s.mode_since);
      v.z() = Climb(o, ego.p_world.z(), s.hover_point.z(), o.descend_speed);
      break;
    }
    case LandingMode::kTranslate:
    case LandingMode::kDescend: {
      const bool watching = o.policy == LandingPolicy::kSpotSelection;
      if (watching && fresh && e.target_clearance_m >= 0 &&
          e.target_clearance_m < o.abort_radius_m) {
        ++s.blocked_run;
      } else if (fresh) {
        s.blocked_run = 0;
      }
      if (s.blocked_run >= o.abort_frames) {
        s.rejected.push_back(s.target);
        s.has_target = false;
        s.relocate_to_z =
            h < o.relocate_below_m ? ego.p_world.z() + o.relocate_climb_m : ego.p_world.z();
        s.hover_point = Vec3(ego.p_world.x(), ego.p_world.y(), s.relocate_to_z);
        Enter(s, LandingMode::kRelocate, in.now);
        break;
      }
      if (s.mode == LandingMode::kTranslate) {
        if (Horizontal(ego.p_world, s.target) <= o.arrive_m) {
          Enter(s, LandingMode::kDescend, in.now);
          break;
        }
        v = Approach(o, ego, s.target, o.translate_speed);
        v.z() = Climb(o, ego.p_world.z(), s.hover_point.z(), o.descend_speed);
        break;
      }
      if (h <= o.commit_height_m) {
        Enter(s, LandingMode::kCommit, in.now);
        break;
      }
      v = Approach(o, ego, s.target, o.translate_speed);
      v.z() = -o.descend_speed;
      break;
    }
    case LandingMode::kRelocate: {
      if (std::abs(ego.p_world.z() - s.relocate_to_z) <= 0.3) {
        s.eval_since = in.now;
        Enter(s, LandingMode::kHoverEval, in.now);
        break;
      }
      v = Approach(o, ego, s.hover_point, o.translate_speed);
      v.z() = Climb(o, ego.p_world.z(), s.relocate_to_z, o.descend_speed);
      break;
    }
    case LandingMode::kCommit:
    case LandingMode::kForced: {
      if (std::abs(ego.v_world.z()) < o.landed_speed) {
        if (s.still_since < 0) s.still_since = in.now;
      } else {
        s.still_since = -1;
      }
      const bool stopped =
          s.still_since >= 0 && static_cast<double>(in.now - s.still_since) >=
                                    o.landed_s * static_cast<double>(kTicksPerSecond);
      if (h <= o.touchdown_height_m || stopped) {
        s.forced = s.mode == LandingMode::kForced;
        Enter(s, LandingMode::kTouchdown, in.now);
        break;
      }
      const double speed = s.mode == LandingMode::kForced ? o.forced_speed : o.descend_speed;
      v = Approach(o, ego, s.target, o.translate_speed);
      v.z() = -speed;
      break;
    }
    case LandingMode::kTouchdown:
      v.z() = -o.forced_speed;  // held down
      break;
    case LandingMode::kSearch: {
      if (fresh && CountAccepted(o, s, e)) {
        s.hover_point = Vec3(s.run_first.x(), s.run_first.y(), ego.p_world.z());
        Commit(s, s.run_first, in.now);
        break;
      }
      if (Horizontal(ego.p_world, s.leg_goal) <= o.arrive_m) {
        if (++s.search_leg >= o.search_legs) {
          s.has_target = true;
          s.target =
              s.has_best ? s.best : Vec3(s.hover_point.x(), s.hover_point.y(), o.ground_height_m);
          Enter(s, LandingMode::kForced, in.now);
          break;
        }
        s.leg_goal = SpiralCorner(o, s.hover_point, s.search_leg);
      }
      v = Approach(o, ego, s.leg_goal, o.translate_speed);
      v.z() = Climb(o, ego.p_world.z(), s.hover_point.z(), o.descend_speed);
      break;
    }
  }
  LandingCommand cmd;
  cmd.stamp = in.now;
  cmd.v_world = v;
  cmd.yaw_rad = s.yaw_rad;
  cmd.mode = s.mode;
  cmd.has_target = s.has_target;
  cmd.target_world = s.target;
  return cmd;
}

}  // namespace uavtb::control
