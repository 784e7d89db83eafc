// Autopilot pieces without a simulator: options validation and the mixer.
#include "uavtb/sim/autopilot.h"

#include <gtest/gtest.h>

#include <numeric>

namespace uavtb::sim {
namespace {

// Body torque and collective produced by rotor thrusts (the forward model).
struct Wrench {
  double collective_n;
  Vec3 torque_body;
};
Wrench Allocate(const QuadrotorParams& p, const std::array<double, 4>& thrust_n) {
  Wrench w{0.0, Vec3::Zero()};
  for (int i = 0; i < 4; ++i) {
    const Vec3 r = RotorPositionBody(p, i);
    w.collective_n += thrust_n[i];
    w.torque_body += r.cross(Vec3(0, 0, thrust_n[i]));
    w.torque_body.z() += kRotorYawSign[i] * p.yaw_moment_coeff_m * thrust_n[i];
  }
  return w;
}

TEST(AutopilotOptionsTest, DefaultsAreValid) { EXPECT_TRUE(AutopilotOptions().Validate().ok()); }

TEST(AutopilotOptionsTest, NonPositiveGainsAndLimitsAreNamed) {
  AutopilotOptions o;
  o.kp_vel_xy = 0.0;
  EXPECT_NE(o.Validate().message().find("kp_vel_xy"), std::string::npos);
  o = AutopilotOptions();
  o.max_tilt_deg = -5.0;
  EXPECT_NE(o.Validate().message().find("max_tilt_deg"), std::string::npos);
  o = AutopilotOptions();
  o.ki_rate_rp = -1.0;
  EXPECT_NE(o.Validate().message().find("ki_rate_rp"), std::string::npos);
  o = AutopilotOptions();
  o.ki_vel_xy = 0.0;  // a zero integral gain is allowed: no integral action
  EXPECT_TRUE(o.Validate().ok());
}

TEST(MixQuadXTest, InvertsTheAllocationInsideTheLimits) {
  const QuadrotorParams p;
  const Vec3 torques[] = {Vec3::Zero(), Vec3(0.3, 0, 0), Vec3(0, -0.4, 0), Vec3(0, 0, 0.05),
                          Vec3(0.2, 0.1, -0.04)};
  for (const Vec3& tau : torques) {
    const auto thrust = MixQuadX(p, 14.0, tau);
    const Wrench w = Allocate(p, thrust);
    EXPECT_NEAR(w.collective_n, 14.0, 1e-9);
    EXPECT_NEAR((w.torque_body - tau).norm(), 0.0, 1e-9) << tau.transpose();
  }
}

TEST(MixQuadXTest, PositiveRollTorqueLoadsTheLeftRotors) {
  const auto thrust = MixQuadX(QuadrotorParams(), 12.0, Vec3(0.2, 0, 0));
  EXPECT_GT(thrust[0], thrust[3]);  // front-left > front-right
  EXPECT_GT(thrust[1], thrust[2]);  // rear-left > rear-right
}

TEST(MixQuadXTest, SaturationKeepsRollPitchAndGivesUpYawFirst) {
  const QuadrotorParams p;
  // Near full collective with a strong roll demand and some yaw: roll/pitch
  // stay exact, the collective is lowered, yaw gets the rest.
  const Vec3 tau(0.5, 0.0, 0.2);
  const auto thrust = MixQuadX(p, 31.0, tau);
  for (double t : thrust) {
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, p.thrust_max_n);
  }
  const Wrench w = Allocate(p, thrust);
  EXPECT_NEAR(w.torque_body.x(), 0.5, 1e-9);
  EXPECT_LT(w.collective_n, 31.0);
  EXPECT_LT(std::abs(w.torque_body.z()), 0.2);
  // Zero collective with a roll demand: thrust is raised to keep authority.
  const Wrench low = Allocate(p, MixQuadX(p, 0.0, Vec3(0.2, 0, 0)));
  EXPECT_NEAR(low.torque_body.x(), 0.2, 1e-9);
  // An impossible roll demand is scaled, never clipped into a pitch error.
  const Wrench huge = Allocate(p, MixQuadX(p, 16.0, Vec3(5.0, 0, 0)));
  EXPECT_NEAR(huge.torque_body.y(), 0.0, 1e-9);
  EXPECT_GT(huge.torque_body.x(), 0.5);
}

}  // namespace
}  // namespace uavtb::sim
