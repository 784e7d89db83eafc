#include "uavtb/control/gimbal.h"

#include <gtest/gtest.h>

#include "uavtb/core/frames.h"
#include "uavtb/sim/world.h"

namespace uavtb::control {
namespace {

VehicleState Level(const Vec3& p, double yaw_rad = 0) {
  VehicleState s;
  s.p_world = p;
  s.q_world_body = QuatFromRpy(0, 0, yaw_rad);
  return s;
}

// The optical axis (camera +x of the mount frame) in the world.
Vec3 Axis(const VehicleState& ego, const Vec3& mount_rpy_deg) {
  return ego.q_world_body.toRotationMatrix() * sim::CameraMountRotation(mount_rpy_deg) *
         Vec3::UnitX();
}

TEST(GimbalTest, ExpectedLeaderIsTheOffsetTakenBackInTheLeaderHeadingFrame) {
  // Leader heading north (+y); follower 20 m behind and 5 m to its left.
  const Vec3 p = ExpectedLeaderPosition(Vec3(-20, 5, -3), Vec3(0, 0, 27), kPi / 2);
  EXPECT_NEAR((p - Vec3(5, 20, 30)).norm(), 0.0, 1e-9);
}

TEST(GimbalTest, TargetIsTheHeldEstimateElseTheTopologyPoint) {
  const Vec3 offset(-18, 6, -3);
  const VehicleState ego = Level(Vec3(0, 0, 27));
  perception::LeaderEstimate leader;
  leader.stamp = FromSeconds(1.0);
  leader.state = perception::TrackState::kCoasting;
  leader.p_world = Vec3(15, -10, 30);  // 13 m from where the topology puts it
  leader.v_world = Vec3(6, 0, 0);
  // Held: the estimate, brought 0.2 s on along its velocity.
  EXPECT_NEAR((GimbalTarget(offset, ego, &leader, FromSeconds(1.2), 0.0) - Vec3(16.2, -10, 30))
                  .norm(),
              0.0, 1e-9);
  // Lost, or none: the topology's point from the fallback heading.
  leader.state = perception::TrackState::kLost;
  EXPECT_NEAR((GimbalTarget(offset, ego, &leader, FromSeconds(1.2), 0.0) - Vec3(18, -6, 30)).norm(),
              0.0, 1e-9);
  EXPECT_NEAR((GimbalTarget(offset, ego, nullptr, 0, kPi / 2) -
               ExpectedLeaderPosition(offset, ego.p_world, kPi / 2))
                  .norm(),
              0.0, 1e-9);
}

TEST(GimbalTest, FirstStepPointsTheOpticalAxisAtTheTarget) {
  GimbalInput in;
  in.ego = Level(Vec3(0, 0, 27), 0.3);
  in.mount_pos_body = Vec3(0.15, 0, 0);
  in.mount_rpy_deg = Vec3(0, 3, 0);
  in.target_world = Vec3(17, 9, 31);
  const GimbalState g = StepGimbal(GimbalOptions{}, in, GimbalState{}, 0.02);
  const Vec3 p_cam = in.ego.p_world + in.ego.q_world_body.toRotationMatrix() * in.mount_pos_body;
  const Vec3 want = (in.target_world - p_cam).normalized();
  EXPECT_GT(Axis(in.ego, GimbalMountRpy(in.mount_rpy_deg, g)).dot(want), 1 - 1e-9);
}

TEST(GimbalTest, PointingSlewsAtTheRateLimitAndHoldsThroughBodyTurns) {
  GimbalOptions opt;
  opt.max_rate_deg_s = 60;
  GimbalInput in;
  in.ego = Level(Vec3::Zero());
  in.target_world = Vec3(20, 0, 0);
  GimbalState g = StepGimbal(opt, in, GimbalState{}, 0.02);
  // The target jumps 45 degrees left: 1.2 degrees per 20 ms step.
  in.target_world = Vec3(20, 20, 0);
  g = StepGimbal(opt, in, g, 0.02);
  EXPECT_NEAR(g.azimuth_deg, 1.2, 1e-9);
  EXPECT_NEAR(g.pan_deg, 1.2, 1e-9);
  // The body yaws 10 degrees left at once: the joints take it out, the
  // pointing in the world moves only by its own slew.
  in.ego = Level(Vec3::Zero(), DegToRad(10));
  g = StepGimbal(opt, in, g, 0.02);
  EXPECT_NEAR(g.azimuth_deg, 2.4, 1e-9);
  EXPECT_NEAR(g.pan_deg, 2.4 - 10.0, 1e-9);
}

TEST(GimbalTest, JointsStayWithinTheirLimits) {
  GimbalOptions opt;
  opt.pan_limit_deg = 30;
  opt.tilt_limit_deg = 20;
  GimbalInput in;
  in.ego = Level(Vec3::Zero());
  in.target_world = Vec3(-5, 20, 30);  // far left, behind and high
  const GimbalState g = StepGimbal(opt, in, GimbalState{}, 0.02);
  EXPECT_DOUBLE_EQ(g.pan_deg, 30);
  EXPECT_DOUBLE_EQ(g.tilt_deg, 20);
}

TEST(GimbalTest, BadOptionsAreNamed) {
  GimbalOptions opt;
  EXPECT_TRUE(opt.Validate().ok());
  opt.max_rate_deg_s = 0;
  EXPECT_NE(opt.Validate().message().find("max_rate_deg_s"), std::string::npos);
  opt = {};
  opt.tilt_limit_deg = 95;
  EXPECT_NE(opt.Validate().message().find("tilt_limit_deg"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::control
