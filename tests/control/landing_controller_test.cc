// Every transition of the landing state machine, on a point-mass vehicle
// that flies the commanded velocity exactly, with scripted estimates of the
// landing-spot pipeline at 10 Hz.
#include "uavtb/control/landing_controller.h"

#include <gtest/gtest.h>

#include <functional>

namespace uavtb::control {
namespace {

using perception::LandingSpotEstimate;

constexpr Tick kDt = 20'000;  // the controller at 50 Hz
constexpr int kTicksPerFrame = 5;

// A spot the pipeline accepts, with `clearance_m` and the committed spot's
// clearance.
LandingSpotEstimate Spot(const Vec3& p, double clearance_m = 5.0, double target_clearance_m = 5.0) {
  LandingSpotEstimate e;
  e.valid = e.found = true;
  e.accepted = clearance_m >= 3.0;
  e.spot_world = p;
  e.clearance_m = clearance_m;
  e.target_clearance_m = target_clearance_m;
  return e;
}

// The options with HOVER_EVAL counting from the first estimate (the tests
// of the other transitions do not wait for a background to settle).
LandingOptions Immediate() {
  LandingOptions o;
  o.min_eval_s = 0;
  return o;
}

class Flight {
 public:
  explicit Flight(LandingOptions o = Immediate()) : opt_(o) { ego_.p_world = Vec3(0, 0, 30); }

  // One controller tick; `estimate` is the pipeline's latest (a new frame
  // every kTicksPerFrame ticks gets a new stamp).
  LandingCommand Step(const LandingSpotEstimate& estimate) {
    LandingInput in;
    in.now = now_;
    in.ego = ego_;
    in.spot = estimate;
    in.spot.stamp = (tick_ / kTicksPerFrame) * kTicksPerFrame * kDt;
    const LandingCommand c = ComputeLanding(opt_, in, state_);
    // The vehicle flies the command until it stands on the floor.
    ego_.v_world = c.v_world;
    if (ego_.p_world.z() <= floor_z_ && ego_.v_world.z() < 0) ego_.v_world.z() = 0;
    ego_.p_world += ego_.v_world * ToSeconds(kDt);
    now_ += kDt;
    ++tick_;
    return c;
  }
  // Steps until `done` or `max_s`; the last command.
  LandingCommand Until(const std::function<bool(const LandingCommand&)>& done,
                       const std::function<LandingSpotEstimate()>& estimate, double max_s) {
    LandingCommand c;
    for (int i = 0; i < static_cast<int>(max_s / ToSeconds(kDt)); ++i) {
      c = Step(estimate());
      if (done(c)) return c;
    }
    return c;
  }
  // Steps one frame (kTicksPerFrame ticks) with the same estimate.
  LandingCommand Frame(const LandingSpotEstimate& e) {
    LandingCommand c;
    for (int i = 0; i < kTicksPerFrame; ++i) c = Step(e);
    return c;
  }
  VehicleState& ego() { return ego_; }
  // Where the vehicle meets the ground in its navigation frame (a height
  // bias of the navigation estimate).
  void set_floor(double z) { floor_z_ = z; }
  LandingState& state() { return state_; }
  double seconds() const { return ToSeconds(now_); }

 private:
  LandingOptions opt_;
  LandingState state_;
  VehicleState ego_;
  Tick now_ = 0;
  int tick_ = 0;
  double floor_z_ = -1e9;
};

auto ModeIs(LandingMode m) {
  return [m](const LandingCommand& c) { return c.mode == m; };
}

TEST(LandingControllerTest, CommitsAfterFiveStableAcceptedFrames) {
  Flight f;
  const Vec3 spot(10, 5, 0);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(f.Frame(Spot(spot)).mode, LandingMode::kHoverEval) << k;
  // A spot that jumps restarts the run; one that is not accepted resets it.
  EXPECT_EQ(f.Frame(Spot(spot + Vec3(3, 0, 0))).mode, LandingMode::kHoverEval);
  for (int k = 0; k < 4; ++k) f.Frame(Spot(spot + Vec3(3, 0, 0)));
  EXPECT_EQ(f.state().mode, LandingMode::kTranslate);
  EXPECT_TRUE(f.state().has_target);
  EXPECT_NEAR(f.state().target.x(), 13, 1e-12);

  Flight g;
  for (int k = 0; k < 4; ++k) g.Frame(Spot(spot));
  g.Frame(Spot(spot, 2.0));  // too small: not accepted
  for (int k = 0; k < 4; ++k) g.Frame(Spot(spot));
  EXPECT_EQ(g.state().mode, LandingMode::kHoverEval);
  g.Frame(Spot(spot));
  EXPECT_EQ(g.state().mode, LandingMode::kTranslate);
}

TEST(LandingControllerTest, CountsNothingBeforeTheMinimumEvaluationTime) {
  // The default waits min_eval_s (4 s) for the background to settle and
  // structure to show: accepted frames before then do not count, and five
  // after it commit.
  const double wait = LandingOptions().min_eval_s;
  Flight f(LandingOptions{});
  const Vec3 spot(6, 2, 0);
  f.Until([&](const LandingCommand&) { return f.seconds() >= wait - 0.1; },
          [&] { return Spot(spot); }, 10);
  EXPECT_EQ(f.state().mode, LandingMode::kHoverEval);
  const LandingCommand c = f.Until(
      ModeIs(LandingMode::kTranslate), [&] { return Spot(spot); }, 5);
  ASSERT_EQ(c.mode, LandingMode::kTranslate);
  EXPECT_GE(f.seconds(), wait + 4 * 0.1);
  EXPECT_LT(f.seconds(), wait + 6 * 0.1);
}

TEST(LandingControllerTest, RepeatedEstimatesCountOnce) {
  // The same stamp held over 50 ticks is one frame, not 50.
  LandingOptions o = Immediate();
  LandingState s;
  LandingInput in;
  in.ego.p_world = Vec3(0, 0, 30);
  in.spot = Spot(Vec3(4, 4, 0));
  in.spot.stamp = 7;
  for (int i = 0; i < 50; ++i) {
    in.now = i * kDt;
    EXPECT_EQ(ComputeLanding(o, in, s).mode, LandingMode::kHoverEval);
  }
}

TEST(LandingControllerTest, TranslatesLevelAtMostTwoMetresPerSecondThenDescends) {
  Flight f;
  const Vec3 spot(30, -20, 0);
  const LandingCommand c = f.Until(
      ModeIs(LandingMode::kDescend), [&] { return Spot(spot); }, 60);
  ASSERT_EQ(c.mode, LandingMode::kDescend);
  EXPECT_LT(std::hypot(f.ego().p_world.x() - 30, f.ego().p_world.y() + 20), 0.5 + 1e-9);
  EXPECT_NEAR(f.ego().p_world.z(), 30, 0.05);
  // The flight took at least the distance at 2 m/s.
  EXPECT_GE(f.seconds(), std::hypot(30, 20) / 2.0);
  const LandingCommand d = f.Step(Spot(spot));
  EXPECT_NEAR(d.v_world.z(), -0.7, 1e-12);
}

TEST(LandingControllerTest, AbortsAfterThreeBlockedFramesAndClimbsWhenLow) {
  Flight f;
  const Vec3 spot(5, 0, 0);
  f.Until(
      ModeIs(LandingMode::kDescend), [&] { return Spot(spot); }, 60);
  // Descend to 7 m (below relocate_below_m) with the spot clear.
  f.Until([&](const LandingCommand&) { return f.ego().p_world.z() < 7.0; },
          [&] { return Spot(spot); }, 60);
  ASSERT_EQ(f.state().mode, LandingMode::kDescend);
  // Two blocked frames and a clear one: no abort; then three in a row.
  f.Frame(Spot(spot, 5, 1.0));
  f.Frame(Spot(spot, 5, 1.0));
  EXPECT_EQ(f.Frame(Spot(spot, 5, 4.0)).mode, LandingMode::kDescend);
  f.Frame(Spot(spot, 5, 1.0));
  f.Frame(Spot(spot, 5, 1.0));
  EXPECT_EQ(f.Frame(Spot(spot, 5, 1.0)).mode, LandingMode::kRelocate);
  // The climb's goal is 5 m above where it aborted (the frame's first
  // tick; the vehicle has climbed for the frame's other four since).
  const double z_abort = f.ego().p_world.z();
  EXPECT_NEAR(f.state().relocate_to_z, z_abort + 5.0, 4 * 0.02 * 0.7 + 1e-9);
  EXPECT_FALSE(f.state().has_target);
  const LandingCommand c = f.Until(
      ModeIs(LandingMode::kHoverEval), [&] { return Spot(spot); }, 30);
  ASSERT_EQ(c.mode, LandingMode::kHoverEval);
  EXPECT_NEAR(f.ego().p_world.z(), f.state().relocate_to_z, 0.3);
  // The aborted spot is not taken again; another one is.
  for (int k = 0; k < 10; ++k) f.Frame(Spot(spot + Vec3(1, 0, 0)));
  EXPECT_EQ(f.state().mode, LandingMode::kHoverEval);
  for (int k = 0; k < 5; ++k) f.Frame(Spot(spot + Vec3(6, 0, 0)));
  EXPECT_EQ(f.state().mode, LandingMode::kTranslate);
}

TEST(LandingControllerTest, AbortHighUpHoldsHeight) {
  Flight f;
  const Vec3 spot(2, 0, 0);
  f.Until(
      ModeIs(LandingMode::kDescend), [&] { return Spot(spot); }, 60);
  const LandingCommand c = f.Until(
      ModeIs(LandingMode::kRelocate), [&] { return Spot(spot, 5, 0.5); }, 1);
  ASSERT_EQ(c.mode, LandingMode::kRelocate);
  EXPECT_NEAR(f.state().relocate_to_z, f.ego().p_world.z(), 1e-12);  // above 8 m: no climb
  EXPECT_EQ(f.Step(Spot(spot, 5, 0.5)).mode, LandingMode::kHoverEval);
}

TEST(LandingControllerTest, CommitsBelowOneAndAHalfMetresAndTouchesDown) {
  Flight f;
  const Vec3 spot(0, 3, 0);
  f.Until(
      ModeIs(LandingMode::kCommit), [&] { return Spot(spot); }, 120);
  ASSERT_EQ(f.state().mode, LandingMode::kCommit);
  EXPECT_LE(f.ego().p_world.z(), 1.5 + 1e-9);
  EXPECT_GT(f.ego().p_world.z(), 1.4);
  // Blocked estimates no longer abort.
  const LandingCommand c = f.Until(
      ModeIs(LandingMode::kTouchdown), [&] { return Spot(spot, 5, 0.1); }, 10);
  ASSERT_EQ(c.mode, LandingMode::kTouchdown);
  EXPECT_FALSE(f.state().forced);
  EXPECT_LE(f.ego().p_world.z(), 0.15 + 1e-9);
  EXPECT_LT(std::hypot(f.ego().p_world.x(), f.ego().p_world.y() - 3), 0.5);
  EXPECT_EQ(f.Step(Spot(spot)).v_world, Vec3(0, 0, -0.3));  // held down
}

TEST(LandingControllerTest, DetectsTheLandingWhenTheNavigationHeightIsOff) {
  // The navigation height reads 1.2 m on the ground: the vehicle stops
  // sinking there, and one second later the land detector declares the
  // touchdown; the command then holds it down.
  Flight f;
  f.set_floor(1.2);
  const Vec3 spot(0, 2, 0);
  f.Until(
      ModeIs(LandingMode::kCommit), [&] { return Spot(spot); }, 120);
  ASSERT_EQ(f.state().mode, LandingMode::kCommit);
  const double committed_s = f.seconds();
  const LandingCommand c = f.Until(
      ModeIs(LandingMode::kTouchdown), [&] { return Spot(spot); }, 10);
  ASSERT_EQ(c.mode, LandingMode::kTouchdown);
  EXPECT_NEAR(f.ego().p_world.z(), 1.2, 0.02);
  // 0.3 m at 0.7 m/s to the floor, then one still second.
  EXPECT_NEAR(f.seconds() - committed_s, 0.3 / 0.7 + 1.0, 0.06);
  EXPECT_NEAR(f.Step(Spot(spot)).v_world.z(), -0.3, 1e-12);
}

TEST(LandingControllerTest, SearchesASquareSpiralAfterTheSearchTime) {
  LandingOptions o = Immediate();
  o.search_after_s = 5;
  o.search_leg_m = 10;
  Flight f(o);
  const LandingSpotEstimate nothing = Spot(Vec3(0, 0, 0), 1.0);  // found, never accepted
  LandingCommand c = f.Until(
      ModeIs(LandingMode::kSearch), [&] { return nothing; }, 10);
  ASSERT_EQ(c.mode, LandingMode::kSearch);
  EXPECT_NEAR(f.seconds(), 5.0, 0.05);
  // The first legs: 10 m east, 10 m north, 20 m west.
  f.Until([&](const LandingCommand&) { return f.state().search_leg == 1; }, [&] { return nothing; },
          30);
  EXPECT_NEAR(f.ego().p_world.x(), 10, 0.6);
  EXPECT_NEAR(f.ego().p_world.y(), 0, 0.6);
  f.Until([&](const LandingCommand&) { return f.state().search_leg == 2; }, [&] { return nothing; },
          30);
  EXPECT_NEAR(f.ego().p_world.y(), 10, 0.6);
  f.Until([&](const LandingCommand&) { return f.state().search_leg == 3; }, [&] { return nothing; },
          30);
  EXPECT_NEAR(f.ego().p_world.x(), -10, 0.6);
  // A spot accepted during the search is flown to.
  for (int k = 0; k < 5; ++k) c = f.Frame(Spot(Vec3(-12, 8, 0)));
  EXPECT_EQ(f.state().mode, LandingMode::kTranslate);
  EXPECT_NEAR(f.state().target.x(), -12, 1e-12);
}

TEST(LandingControllerTest, NothingSafeEndsInAForcedSlowDescentOnTheBestSpot) {
  LandingOptions o = Immediate();
  o.search_after_s = 2;
  o.search_legs = 3;
  o.search_leg_m = 5;
  Flight f(o);
  int frame = 0;
  // Nothing is ever accepted; the largest clearance seen is at (3, -2), in
  // the fifth frame (ticks 20 to 24).
  const auto estimate = [&] {
    ++frame;
    return frame > 20 && frame <= 25 ? Spot(Vec3(3, -2, 0), 2.5) : Spot(Vec3(-1, 1, 0), 1.0);
  };
  LandingCommand c = f.Until(ModeIs(LandingMode::kForced), estimate, 120);
  ASSERT_EQ(c.mode, LandingMode::kForced);
  EXPECT_EQ(f.state().search_leg, 3);
  EXPECT_NEAR(f.state().target.x(), 3, 1e-12);
  EXPECT_NEAR(f.state().target.y(), -2, 1e-12);
  c = f.Step(estimate());
  EXPECT_NEAR(c.v_world.z(), -0.3, 1e-12);
  c = f.Until(ModeIs(LandingMode::kTouchdown), estimate, 200);
  ASSERT_EQ(c.mode, LandingMode::kTouchdown);
  EXPECT_TRUE(f.state().forced);
}

// While it evaluates, the vehicle circles the point wander_radius_m in -y
// of where it started at the wander speed (parallax for the structure
// evidence); wander_speed 0 holds the start.
TEST(LandingControllerTest, HoverEvaluationFliesTheWanderCircle) {
  Flight f;
  const double r = LandingOptions().wander_radius_m, speed = LandingOptions().wander_speed;
  const Vec3 centre(0, -r, 30);
  double speed_sum = 0;
  int samples = 0;
  double farthest = 0;
  for (int i = 0; i < static_cast<int>(15.0 / 0.02); ++i) {  // before T_search
    const LandingCommand c = f.Step(LandingSpotEstimate{});
    ASSERT_EQ(c.mode, LandingMode::kHoverEval);
    EXPECT_NEAR(std::hypot(f.ego().p_world.x() - centre.x(), f.ego().p_world.y() - centre.y()), r,
                0.05);
    speed_sum += c.v_world.head<2>().norm();
    ++samples;
    farthest = std::max(farthest, (f.ego().p_world - Vec3(0, 0, 30)).norm());
  }
  EXPECT_NEAR(speed_sum / samples, speed, 0.01);
  EXPECT_GT(farthest, 2 * r - 0.1);  // across the circle from the start
  LandingOptions still = Immediate();
  still.wander_speed = 0;
  Flight g(still);
  for (int i = 0; i < 500; ++i) g.Step(LandingSpotEstimate{});
  EXPECT_LT((g.ego().p_world - Vec3(0, 0, 30)).norm(), 1e-9);
}

TEST(LandingControllerTest, StraightDownIgnoresTheCamera) {
  // The baseline: no spot, blocked estimates throughout; it still commits
  // to the point below after min_eval_s and lands there.
  LandingOptions o;
  o.policy = LandingPolicy::kStraightDown;
  Flight f(o);
  f.ego().p_world = Vec3(3, -4, 10);
  const LandingSpotEstimate blocked = Spot(Vec3(20, 20, 0), 1.0, 0.2);
  LandingCommand c = f.Until(
      ModeIs(LandingMode::kTranslate), [&] { return blocked; }, 10);
  ASSERT_EQ(c.mode, LandingMode::kTranslate);
  EXPECT_NEAR(f.seconds(), o.min_eval_s, 0.03);
  EXPECT_NEAR(f.state().target.x(), 3, 1e-9);
  EXPECT_NEAR(f.state().target.y(), -4, 1e-9);
  c = f.Until(
      ModeIs(LandingMode::kTouchdown), [&] { return blocked; }, 60);
  ASSERT_EQ(c.mode, LandingMode::kTouchdown);
  EXPECT_LT(std::hypot(f.ego().p_world.x() - 3, f.ego().p_world.y() + 4), 0.5);
  EXPECT_EQ(f.state().rejected.size(), 0u);
}

TEST(LandingControllerTest, OptionsAreChecked) {
  EXPECT_TRUE(LandingOptions{}.Validate().ok());
  LandingOptions o;
  o.translate_speed = 0;
  EXPECT_EQ(o.Validate().message(), "landing: translate_speed must be in [0.001, 50], got 0");
  o = {};
  o.commit_height_m = 0.1;
  EXPECT_EQ(o.Validate().message(), "landing: commit_height_m must exceed touchdown_height_m");
}

}  // namespace
}  // namespace uavtb::control
