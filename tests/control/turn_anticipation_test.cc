// The formation controller brings an aged estimate of a turning leader to
// now along the arc it flies, and turns the leader's velocity with it.
#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/control/formation_controller.h"
#include "uavtb/core/frames.h"

namespace uavtb::control {
namespace {

using perception::TrackState;

// A leader at 6 m/s turning left at omega about (0, 0, 30), radius 6 / omega.
struct Turn {
  double omega = 0.15;
  double speed = 6.0;
  double Heading(double t) const { return omega * t; }
  Vec3 Position(double t) const {
    const double r = speed / omega;
    return Vec3(r * std::sin(omega * t), r * (1 - std::cos(omega * t)), 30);
  }
  Vec3 Velocity(double t) const {
    return speed * Vec3(std::cos(Heading(t)), std::sin(Heading(t)), 0);
  }
};

perception::LeaderEstimate EstimateAt(const Turn& turn, double t) {
  perception::LeaderEstimate e;
  e.stamp = e.available = FromSeconds(t);
  e.state = TrackState::kTracked;
  e.has_measurement = true;
  e.p_world = turn.Position(t);
  e.v_world = turn.Velocity(t);
  e.heading_rad = turn.Heading(t);
  return e;
}

TEST(TurnAnticipationTest, AgedEstimateOfATurningLeaderIsCarriedAlongItsArc) {
  const Turn turn;
  FormationOptions opt;
  FormationState state;
  // Four seconds of fresh estimates at 15 Hz teach the heading rate.
  for (int k = 0; k <= 60; ++k) {
    const double t = k / 15.0;
    FormationInput in;
    in.now = FromSeconds(t);
    in.leader = EstimateAt(turn, t);
    in.ego.p_world = turn.Position(t) + RotZ(turn.Heading(t)) * opt.offset_leader_frame;
    in.ego.v_world = turn.Velocity(t);
    ComputeFormation(opt, in, state, 1.0 / 15);
  }
  ASSERT_NEAR(state.leader_heading_rate, turn.omega, 2e-3);
  // Now 0.4 s later, with the last estimate held: the follower sits on the
  // true desired point, so the error left is the extrapolation's.
  const double t0 = 4.0, now = 4.4;
  FormationInput in;
  in.now = FromSeconds(now);
  in.leader = EstimateAt(turn, t0);
  in.ego.p_world = turn.Position(now) + RotZ(turn.Heading(now)) * opt.offset_leader_frame;
  in.ego.v_world = turn.Velocity(now);
  const VelocityCommand cmd = ComputeFormation(opt, in, state, 1.0 / 15);
  // A straight-line extrapolation would leave 0.5 omega v age^2 = 0.07 m
  // of the leader's own displacement behind; the arc leaves almost nothing.
  EXPECT_LT(cmd.error_world.norm(), 0.01);
  // The command carries the leader's velocity turned to now, and the offset
  // swinging with the heading rate (weighted by kff and kd: it is also the
  // error rate).
  const Vec3 v_swing = turn.omega * Vec3(-(RotZ(turn.Heading(now)) * opt.offset_leader_frame).y(),
                                         (RotZ(turn.Heading(now)) * opt.offset_leader_frame).x(), 0);
  EXPECT_LT((cmd.v_world - (turn.Velocity(now) + (opt.kff + opt.kd) * v_swing)).norm(), 0.05);
}

TEST(TurnAnticipationTest, WithAGimbalTheNoseKeepsTheLeaderHeadingWhenSlow) {
  const Turn turn;
  FormationOptions opt;
  opt.offset_leader_frame = Vec3(-18, 12, -3);  // behind and to the left
  FormationState state;
  FormationInput in;
  in.leader = EstimateAt(turn, 0);
  in.ego.p_world = turn.Position(0) + opt.offset_leader_frame;
  EXPECT_NEAR(ComputeFormation(opt, in, state, 0.02).yaw_rad,
              std::atan2(-12, 18), 1e-9);  // facing the leader
  in.yaw = YawMode::kLeaderHeading;
  // Hovering (below heading_rate_min_speed): no course to fly along.
  EXPECT_NEAR(ComputeFormation(opt, in, state, 0.02).yaw_rad, 0.0, 1e-9);
}

// With a gimbal, a follower beside its leader's track points its nose along
// its own course (whoever follows it keys on that course and sees this
// body), one straight behind along the formation heading.
TEST(TurnAnticipationTest, WithAGimbalAFollowerBesideTheTrackFliesNoseAlongItsCourse) {
  const Turn turn;
  FormationInput in;
  in.yaw = YawMode::kLeaderHeading;
  in.leader = EstimateAt(turn, 0);  // heading 0
  // Swinging against the leader's turn, as a follower behind it does.
  const double course = -0.4;
  in.ego.v_world = 5.0 * Vec3(std::cos(course), std::sin(course), 0);
  for (const double lateral_m : {12.0, -6.0}) {
    FormationOptions opt;
    opt.offset_leader_frame = Vec3(-18, lateral_m, -3);
    in.ego.p_world = turn.Position(0) + opt.offset_leader_frame;
    FormationState state;
    EXPECT_NEAR(ComputeFormation(opt, in, state, 0.02).yaw_rad, course, 1e-9) << lateral_m;
  }
  FormationOptions behind;
  behind.offset_leader_frame = Vec3(-20, 0, -3);
  in.ego.p_world = turn.Position(0) + behind.offset_leader_frame;
  FormationState state;
  EXPECT_NEAR(ComputeFormation(behind, in, state, 0.02).yaw_rad, 0.0, 1e-9);
}

}  // namespace
}  // namespace uavtb::control
