#include "uavtb/control/formation_controller.h"

#include <gtest/gtest.h>

#include "uavtb/core/frames.h"

namespace uavtb::control {
namespace {

using perception::TrackState;

constexpr double kDt = 0.02;  // 50 Hz controller

// Leader at (100, 50, 30) heading +y at 6 m/s; follower exactly 20 m behind.
FormationInput InFormation(Tick now = FromSeconds(1.0)) {
  FormationInput in;
  in.now = now;
  in.leader.stamp = now;
  in.leader.available = now;
  in.leader.state = TrackState::kTracked;
  in.leader.has_measurement = true;
  in.leader.p_world = Vec3(100, 50, 30);
  in.leader.v_world = Vec3(0, 6, 0);
  in.leader.heading_rad = kPi / 2;
  in.ego.p_world = Vec3(100, 30, 30);
  in.ego.v_world = Vec3(0, 6, 0);
  in.ego.q_world_body = QuatFromRpy(0, 0, kPi / 2);
  return in;
}

TEST(FormationControllerTest, ZeroErrorCommandsLeaderVelocity) {
  FormationOptions opt;
  FormationState state;
  const VelocityCommand cmd = ComputeFormation(opt, InFormation(), state, kDt);
  EXPECT_EQ(cmd.mode, FormationMode::kFollowing);
  EXPECT_NEAR((cmd.v_world - Vec3(0, 6, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(cmd.error_world.norm(), 0.0, 1e-9);
  EXPECT_NEAR(cmd.yaw_rad, kPi / 2, 1e-9);
}

TEST(FormationControllerTest, OffsetIsInTheLeaderHeadingFrame) {
  FormationOptions opt;
  opt.offset_leader_frame = Vec3(-20, 5, 2);  // behind, 5 m to the leader's left, 2 m up
  FormationState state;
  FormationInput in = InFormation();
  const VelocityCommand cmd = ComputeFormation(opt, in, state, kDt);
  // Heading +y: the leader's left is -x.
  EXPECT_NEAR((cmd.error_world - Vec3(-5, 0, 2)).norm(), 0.0, 1e-9);
}

TEST(FormationControllerTest, PositionErrorCommandsTowardsDesiredPoint) {
  FormationOptions opt;
  FormationState state;
  FormationInput in = InFormation();
  in.ego.p_world += Vec3(3, -2, -1);  // right of, behind and below the desired point
  const VelocityCommand cmd = ComputeFormation(opt, in, state, kDt);
  const Vec3 toward = Vec3(-3, 2, 1).normalized();
  const Vec3 correction = cmd.v_world - in.leader.v_world;
  EXPECT_GT(correction.normalized().dot(toward), 0.99);
  EXPECT_NEAR(correction.norm(), opt.kp * std::sqrt(14.0) + opt.ki * std::sqrt(14.0) * kDt, 1e-6);
}

TEST(FormationControllerTest, EstimateIsExtrapolatedToNow) {
  FormationOptions opt;
  FormationState state;
  FormationInput in = InFormation();
  // The estimate is 0.1 s old: the leader has moved 0.6 m along +y since.
  in.leader.stamp = in.now - FromSeconds(0.1);
  in.ego.p_world.y() += 0.6;
  EXPECT_NEAR(ComputeFormation(opt, in, state, kDt).error_world.norm(), 0.0, 1e-9);
}

TEST(FormationControllerTest, TurningLeaderSwingsTheOffsetIntoTheFeedForward) {
  FormationOptions opt;
  FormationState state;
  const double omega = 0.2;  // rad/s, leader heading rate
  VelocityCommand cmd;
  Vec3 offset_world = Vec3::Zero();
  // 4 s of estimates at 15 Hz, controller at the same rate: the heading
  // tracker (time constant heading_rate_tau_s) has long settled.
  for (int k = 0; k <= 60; ++k) {
    FormationInput in = InFormation(FromSeconds(1.0) + k * 66'000);
    in.leader.heading_rad = kPi / 2 + omega * ToSeconds(k * 66'000);
    in.leader.v_world =
        6.0 * Vec3(std::cos(in.leader.heading_rad), std::sin(in.leader.heading_rad), 0);
    offset_world = RotZ(in.leader.heading_rad) * opt.offset_leader_frame;
    in.ego.p_world = in.leader.p_world + offset_world;  // on the desired point
    in.ego.v_world = in.leader.v_world;
    cmd = ComputeFormation(opt, in, state, 0.066);
  }
  EXPECT_NEAR(state.leader_heading_rate, omega, 1e-3);
  // omega z x offset, weighted by kff and by kd (it is also the error rate).
  const Vec3 swing = omega * Vec3(-offset_world.y(), offset_world.x(), 0);
  const Vec3 extra = cmd.v_world - 6.0 * Vec3(std::cos(kPi / 2 + omega * 3.96),
                                              std::sin(kPi / 2 + omega * 3.96), 0);
  EXPECT_NEAR((extra - (opt.kff + opt.kd) * swing).norm(), 0.0, 0.05);

  FormationOptions no_ff = opt;
  no_ff.heading_rate_ff = 0;
  FormationState state2;
  FormationInput in = InFormation();
  for (int k = 0; k < 3; ++k) {
    in.leader.stamp = in.now = FromSeconds(1.0) + k * 66'000;
    in.leader.heading_rad = kPi / 2 + 0.2 * k;
    in.ego.p_world = in.leader.p_world + RotZ(in.leader.heading_rad) * opt.offset_leader_frame;
    cmd = ComputeFormation(no_ff, in, state2, 0.066);
  }
  EXPECT_GT(state2.leader_heading_rate, 0.1);
  // Without the swing term the command is the leader's velocity plus the
  // PI action on the error (the follower moves with the leader: no D term).
  EXPECT_NEAR((cmd.v_world - in.leader.v_world - no_ff.kp * cmd.error_world -
               no_ff.ki * state2.integral)
                  .norm(),
              0.0, 1e-9);
}

TEST(FormationControllerTest, HeadingJumpOrSlowLeaderIsNotATurn) {
  FormationOptions opt;
  FormationState state;
  FormationInput in = InFormation();
  ComputeFormation(opt, in, state, kDt);
  // The held heading snaps to the velocity direction: 90 deg in one frame.
  in.now = in.leader.stamp = in.now + 66'000;
  in.leader.heading_rad += kPi / 2;
  ComputeFormation(opt, in, state, kDt);
  EXPECT_EQ(state.leader_heading_rate, 0.0);
  // A slow leader's heading is not differentiated at all.
  in.leader.v_world = Vec3(0, 1, 0);
  in.now = in.leader.stamp = in.now + 66'000;
  in.leader.heading_rad += 0.02;
  ComputeFormation(opt, in, state, kDt);
  EXPECT_EQ(state.leader_heading_rate, 0.0);
}

TEST(FormationControllerTest, AHeadingJumpTurnsTheOffsetAtMostAtTheMaximumRate) {
  FormationOptions opt;
  opt.max_heading_rate = 0.35;
  FormationState state;
  FormationInput in = InFormation();
  ComputeFormation(opt, in, state, kDt);
  // A fresh track on a hovering leader reads a heading from noise, 160 deg
  // off: the offset's frame turns 0.35 rad/s towards it, not at once.
  in.now = in.leader.stamp = in.now + 66'000;
  in.leader.heading_rad -= DegToRad(160);
  ComputeFormation(opt, in, state, kDt);
  EXPECT_NEAR(state.leader_heading, kPi / 2 - 0.35 * 0.066, 1e-9);
  EXPECT_EQ(state.leader_heading_rate, 0.0);
}

TEST(FormationControllerTest, HeadingNoiseHardlyMovesTheRateOrTheOffset) {
  FormationOptions opt;
  opt.heading_rate_tau_s = 1.0;
  FormationState state;
  double worst_rate = 0, worst_heading = 0;
  for (int k = 0; k <= 150; ++k) {  // 10 s at 15 Hz of +-1.1 deg frame-to-frame noise
    FormationInput in = InFormation(FromSeconds(1.0) + k * 66'000);
    in.leader.heading_rad = kPi / 2 + (k % 2 == 0 ? 0.02 : -0.02);
    ComputeFormation(opt, in, state, 0.066);
    if (k > 30) {
      worst_rate = std::max(worst_rate, std::abs(state.leader_heading_rate));
      worst_heading = std::max(worst_heading, std::abs(state.leader_heading - kPi / 2));
    }
  }
  // The raw frame-to-frame difference is +-0.6 rad/s (12 m/s of swing at 20 m).
  EXPECT_LT(worst_rate, 0.03);
  EXPECT_LT(worst_heading, 0.01);
}

TEST(FormationControllerTest, SaturatesHorizontalSpeedAndClimb) {
  FormationOptions opt;
  FormationState state;
  FormationInput in = InFormation();
  in.ego.p_world = Vec3(0, 0, 0);  // far away and 30 m below
  const VelocityCommand cmd = ComputeFormation(opt, in, state, kDt);
  EXPECT_NEAR(cmd.v_world.head<2>().norm(), opt.max_speed, 1e-9);
  EXPECT_NEAR(cmd.v_world.z(), opt.max_climb, 1e-9);
  in.ego.p_world = Vec3(100, 30, 80);  // far above
  EXPECT_NEAR(ComputeFormation(opt, in, state, kDt).v_world.z(), -opt.max_climb, 1e-9);
}

TEST(FormationControllerTest, IntegralClampsAndDoesNotWindUpWhileSaturated) {
  FormationOptions opt;
  opt.ki = 0.5;
  opt.integrator_limit = 1.0;
  FormationState state;
  FormationInput in = InFormation();
  in.ego.p_world += Vec3(0, 0, -2);  // small, steady error: unsaturated
  for (int i = 0; i < 1000; ++i) ComputeFormation(opt, in, state, kDt);
  EXPECT_NEAR(opt.ki * state.integral.z(), opt.integrator_limit, 1e-9);
  EXPECT_NEAR(state.integral.head<2>().norm(), 0.0, 1e-9);

  // Saturated horizontally: the horizontal integral must not grow.
  FormationState sat_state;
  in = InFormation();
  in.ego.p_world += Vec3(0, -200, 0);
  for (int i = 0; i < 100; ++i) ComputeFormation(opt, in, sat_state, kDt);
  EXPECT_NEAR(sat_state.integral.head<2>().norm(), 0.0, 1e-9);
}

TEST(FormationControllerTest, CoastingFollowsPredictionWithFrozenIntegral) {
  FormationOptions opt;
  FormationState state;
  FormationInput in = InFormation();
  in.ego.p_world += Vec3(1, 0, 0);
  ComputeFormation(opt, in, state, kDt);
  const Vec3 integral = state.integral;
  in.leader.state = TrackState::kCoasting;
  in.leader.has_measurement = false;
  const VelocityCommand cmd = ComputeFormation(opt, in, state, kDt);
  EXPECT_EQ(cmd.mode, FormationMode::kCoasting);
  EXPECT_EQ(state.integral, integral);
  EXPECT_LT(cmd.v_world.x(), 0.0);  // still correcting towards the desired point
}

TEST(FormationControllerTest, LostHoldsLastCommandThenHovers) {
  FormationOptions opt;
  opt.lost_hold_s = 2.0;
  FormationState state;
  FormationInput in = InFormation();
  const VelocityCommand following = ComputeFormation(opt, in, state, kDt);
  in.leader.state = TrackState::kLost;
  const Tick t_lost = in.now + FromMs(20);
  for (Tick t = t_lost; t < t_lost + FromSeconds(2.0); t += FromMs(20)) {
    in.now = t;
    const VelocityCommand cmd = ComputeFormation(opt, in, state, kDt);
    ASSERT_EQ(cmd.mode, FormationMode::kLostHold) << ToSeconds(t - t_lost);
    EXPECT_EQ(cmd.v_world, following.v_world);
    EXPECT_EQ(cmd.yaw_rad, following.yaw_rad);
  }
  in.now = t_lost + FromSeconds(2.0);
  VelocityCommand cmd = ComputeFormation(opt, in, state, kDt);
  EXPECT_EQ(cmd.mode, FormationMode::kLostHover);
  EXPECT_EQ(cmd.v_world, Vec3::Zero());
  EXPECT_EQ(cmd.yaw_rad, following.yaw_rad);
  in.now += FromSeconds(10.0);
  EXPECT_EQ(ComputeFormation(opt, in, state, kDt).mode, FormationMode::kLostHover);
  EXPECT_EQ(state.integral, Vec3::Zero());

  // Re-acquired: following again; a later loss restarts the hold timer.
  in.leader.state = TrackState::kTracked;
  EXPECT_EQ(ComputeFormation(opt, in, state, kDt).mode, FormationMode::kFollowing);
  in.leader.state = TrackState::kLost;
  in.now += FromMs(20);
  EXPECT_EQ(ComputeFormation(opt, in, state, kDt).mode, FormationMode::kLostHold);
}

TEST(FormationControllerTest, NeverSeenLeaderHoversAtCurrentYaw) {
  FormationState state;
  FormationInput in;
  in.ego.q_world_body = QuatFromRpy(0, 0, 0.7);
  const VelocityCommand cmd = ComputeFormation({}, in, state, kDt);
  EXPECT_EQ(cmd.mode, FormationMode::kLostHover);
  EXPECT_EQ(cmd.v_world, Vec3::Zero());
  EXPECT_NEAR(cmd.yaw_rad, 0.7, 1e-12);
}

TEST(FormationControllerTest, YawPointsAtTheLeader) {
  FormationState state;
  FormationInput in = InFormation();
  in.ego.p_world = Vec3(80, 50, 30);  // leader due +x of the follower
  EXPECT_NEAR(ComputeFormation({}, in, state, kDt).yaw_rad, 0.0, 1e-9);
}

TEST(FormationControllerTest, ValidateNamesTheBadKey) {
  EXPECT_TRUE(FormationOptions{}.Validate().ok());
  FormationOptions o;
  o.kp = -1;
  EXPECT_NE(o.Validate().message().find("kp"), std::string::npos);
  o = {};
  o.max_speed = 0;
  EXPECT_NE(o.Validate().message().find("max_speed"), std::string::npos);
  o = {};
  o.lost_hold_s = -0.1;
  EXPECT_NE(o.Validate().message().find("lost_hold_s"), std::string::npos);
  o = {};
  o.offset_leader_frame.x() = std::nan("");
  EXPECT_NE(o.Validate().message().find("offset_leader_frame"), std::string::npos);
}

TEST(FormationModeTest, Names) {
  EXPECT_STREQ(FormationModeName(FormationMode::kFollowing), "following");
  EXPECT_STREQ(FormationModeName(FormationMode::kLostHover), "lost_hover");
  EXPECT_STREQ(perception::TrackStateName(TrackState::kCoasting), "coasting");
}

}  // namespace
}  // namespace uavtb::control
