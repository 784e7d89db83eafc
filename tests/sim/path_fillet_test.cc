#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/core/frames.h"
#include "uavtb/sim/autopilot.h"

namespace uavtb::sim {
namespace {

double HeadingOf(const Vec3& a, const Vec3& b) { return std::atan2(b.y() - a.y(), b.x() - a.x()); }

TEST(PathFilletTest, RightAngleCornerBecomesTangentArc) {
  const std::vector<Waypoint> path = {{Vec3(100, 0, 30), 6}, {Vec3(100, 100, 30), 8}};
  const auto out = FilletCorners(Vec3(0, 0, 30), path, 20.0);
  ASSERT_GT(out.size(), 10u);
  // Tangent points 20 m before and after the corner; every arc point 20 m
  // from the centre (80, 20).
  EXPECT_NEAR((out.front().p_world - Vec3(80, 0, 30)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((out[out.size() - 2].p_world - Vec3(100, 20, 30)).norm(), 0.0, 1e-9);
  for (size_t i = 0; i + 1 < out.size(); ++i) {
    EXPECT_NEAR((out[i].p_world.head<2>() - Vec2(80, 20)).norm(), 20.0, 1e-9);
    EXPECT_EQ(out[i].speed_mps, 6);
  }
  EXPECT_EQ(out.back().p_world, Vec3(100, 100, 30));
  EXPECT_EQ(out.back().speed_mps, 8);
  // No heading step larger than the sampling step (5 degrees).
  double prev = HeadingOf(Vec3(0, 0, 30), out.front().p_world);
  for (size_t i = 1; i < out.size(); ++i) {
    const double h = HeadingOf(out[i - 1].p_world, out[i].p_world);
    EXPECT_LE(std::abs(WrapAngle(h - prev)), DegToRad(5.0) + 1e-9);
    prev = h;
  }
}

TEST(PathFilletTest, RightTurnCurvesRightAndShortLegsShrinkTheRadius) {
  const std::vector<Waypoint> path = {{Vec3(10, 0, 30), 6}, {Vec3(10, -10, 30), 6}};
  const auto out = FilletCorners(Vec3(0, 0, 30), path, 50.0);
  // Only half of the 10 m outgoing leg is available: radius 5 m.
  EXPECT_NEAR((out.front().p_world - Vec3(5, 0, 30)).norm(), 0.0, 1e-9);
  for (size_t i = 0; i + 1 < out.size(); ++i) {
    EXPECT_NEAR((out[i].p_world.head<2>() - Vec2(5, -5)).norm(), 5.0, 1e-9);
    EXPECT_LE(out[i].p_world.y(), 1e-9);
  }
}

TEST(PathFilletTest, StraightPathsAndZeroRadiusAreUnchanged) {
  const std::vector<Waypoint> straight = {{Vec3(10, 0, 30), 6}, {Vec3(20, 0, 30), 6}};
  EXPECT_EQ(FilletCorners(Vec3::Zero(), straight, 20.0).size(), 2u);
  const std::vector<Waypoint> corner = {{Vec3(10, 0, 30), 6}, {Vec3(10, 10, 30), 6}};
  EXPECT_EQ(FilletCorners(Vec3::Zero(), corner, 0.0).size(), 2u);
}

}  // namespace
}  // namespace uavtb::sim

namespace uavtb::sim {
namespace {

TEST(EntryTurnTest, TurnsOntoACourseTowardTheTargetAtTheRadius) {
  // Flying east at 8 m/s, new target 60 degrees to the left, 200 m away.
  const Vec3 p(0, 0, 30), v(8, 0, 0);
  const Waypoint target{Vec3(100, 173.2, 30), 8};
  const auto arc = EntryTurn(p, v, target, 40.0);
  ASSERT_GE(arc.size(), 10u);
  for (const auto& w : arc) {
    EXPECT_NEAR((w.p_world.head<2>() - Vec2(0, 40)).norm(), 40.0, 1e-9);  // centre on the left
    EXPECT_EQ(w.p_world.z(), 30);
  }
  // The last arc point heads at the target within the 5 degree sampling step.
  const Vec3& q = arc.back().p_world;
  const Vec2 tangent = Eigen::Rotation2Dd(kPi / 2) * (q.head<2>() - Vec2(0, 40)).normalized();
  const Vec2 to_target = (target.p_world - q).head<2>().normalized();
  EXPECT_GT(tangent.dot(to_target), std::cos(DegToRad(5.0)));
}

TEST(EntryTurnTest, NothingWhenSlowOrAlreadyOnCourse) {
  const Waypoint ahead{Vec3(100, 0, 30), 8};
  EXPECT_TRUE(EntryTurn(Vec3(0, 0, 30), Vec3(0.5, 0, 0), ahead, 40.0).empty());
  EXPECT_TRUE(EntryTurn(Vec3(0, 0, 30), Vec3(8, 0, 0), ahead, 40.0).empty());
}

}  // namespace
}  // namespace uavtb::sim
