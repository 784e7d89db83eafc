#include "uavtb/sim/navigation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "uavtb/core/frames.h"

namespace uavtb::sim {
namespace {

constexpr Tick kStep = 2000;  // 2 ms

// A vehicle flying east at 6 m/s, turning slowly.
VehicleState Truth(Tick t) {
  const double s = ToSeconds(t);
  VehicleState v;
  v.stamp = t;
  v.p_world = Vec3(6 * s, 0.1 * s * s, 30);
  v.v_world = Vec3(6, 0.2 * s, 0);
  v.q_world_body = QuatFromRpy(0.05, -0.02, 0.01 * s);
  v.w_body = Vec3(0, 0, 0.01);
  return v;
}

NavigationOptions Quiet() {
  NavigationOptions o;
  o.position_sigma_m = o.vertical_sigma_m = o.position_bias_sigma_m = o.vertical_bias_sigma_m = 0;
  o.velocity_sigma = o.attitude_sigma_deg = o.attitude_bias_sigma_deg = o.heading_bias_sigma_deg =
      0;
  o.rate_sigma_deg_s = 0;
  return o;
}

TEST(NavigationTest, TruthIsTheTrueStateExactly) {
  NavigationOptions o;
  o.model = NavigationOptions::Model::kTruth;
  Navigation nav(o, 1, "v", kStep);
  for (Tick t = 0; t < 1000000; t += kStep) {
    const VehicleState e = nav.Update(t, Truth(t));
    ASSERT_EQ(e.p_world, Truth(t).p_world);
    ASSERT_EQ(e.v_world, Truth(t).v_world);
    ASSERT_EQ(e.q_world_body.coeffs(), Truth(t).q_world_body.coeffs());
  }
}

TEST(NavigationTest, TheStreamIsTheVehicles) {
  const NavigationOptions o;
  Navigation a(o, 7, "leader", kStep), b(o, 7, "leader", kStep), c(o, 7, "follower", kStep),
      d(o, 8, "leader", kStep);
  for (Tick t = 0; t < 200000; t += kStep) {
    const Vec3 pa = a.Update(t, Truth(t)).p_world;
    EXPECT_EQ(pa, b.Update(t, Truth(t)).p_world);
    EXPECT_NE(pa, c.Update(t, Truth(t)).p_world);
    EXPECT_NE(pa, d.Update(t, Truth(t)).p_world);
  }
}

TEST(NavigationTest, TheBiasHasItsDeviationAndIsSmooth) {
  // 40 vehicles x 600 s: the horizontal bias's deviation is position_bias_sigma_m
  // (0.5 m), the vertical's vertical_bias_sigma_m (1 m); between two camera
  // frames (66 ms) it moves by millimetres (a second-order process), while
  // the white solution noise is drawn at rate_hz and held in between.
  NavigationOptions o;
  o.position_sigma_m = o.vertical_sigma_m = 0;
  double sum_h = 0, sum_v = 0, worst_66ms = 0;
  long n = 0;
  for (int k = 0; k < 40; ++k) {
    Navigation nav(o, 3, "v" + std::to_string(k), kStep);
    Vec3 at_frame = Vec3::Zero();
    for (Tick t = 0; t <= 600 * kTicksPerSecond; t += kStep) {
      const Vec3 err = nav.Update(t, Truth(t)).p_world - Truth(t).p_world;
      if (t % 66000 == 0) {
        if (t > 0) worst_66ms = std::max(worst_66ms, (err - at_frame).head<2>().norm());
        at_frame = err;
      }
      if (t % kTicksPerSecond == 0) {
        sum_h += err.x() * err.x() + err.y() * err.y();
        sum_v += err.z() * err.z();
        ++n;
      }
    }
  }
  EXPECT_NEAR(std::sqrt(sum_h / (2 * n)), 0.5, 0.1);
  EXPECT_NEAR(std::sqrt(sum_v / n), 1.0, 0.2);
  EXPECT_LT(worst_66ms, 0.01);
}

TEST(NavigationTest, WhiteNoiseIsDrawnPerSolutionAndHeld) {
  NavigationOptions o = Quiet();
  o.position_sigma_m = 0.02;
  o.rate_hz = 50;  // a solution every 20 ms: 10 steps
  Navigation nav(o, 1, "v", kStep);
  std::vector<double> errors;
  for (Tick t = 0; t < 20 * kTicksPerSecond; t += kStep) {
    errors.push_back(nav.Update(t, Truth(t)).p_world.x() - Truth(t).p_world.x());
  }
  double sum = 0;
  int changes = 0;
  for (size_t i = 0; i < errors.size(); ++i) {
    if (i % 10 != 0) {
      EXPECT_NEAR(errors[i], errors[i - 1], 1e-9) << "held between solutions";
    } else if (i > 0) {
      changes += errors[i] != errors[i - 1];
    }
    sum += errors[i] * errors[i];
  }
  EXPECT_EQ(changes, static_cast<int>(errors.size() / 10) - 1);
  EXPECT_NEAR(std::sqrt(sum / errors.size()), 0.02, 0.003);
}

TEST(NavigationTest, LatencyDelaysTheState) {
  NavigationOptions o = Quiet();
  o.latency_ms = 40;
  Navigation nav(o, 1, "v", kStep);
  for (Tick t = 0; t < kTicksPerSecond; t += kStep) {
    const VehicleState e = nav.Update(t, Truth(t));
    const Tick seen = std::max<Tick>(0, t - 40000);
    ASSERT_NEAR((e.p_world - Truth(seen).p_world).norm(), 0, 1e-12) << t;
    EXPECT_EQ(e.stamp, t);
  }
}

TEST(NavigationTest, AnOutageLetsThePositionDriftUntilTheFixReturns) {
  NavigationOptions o = Quiet();
  o.dropout_every_s = 20;
  o.dropout_s = 5;
  o.dropout_start_s = 10;
  o.dropout_drift_mps = 0.5;
  Navigation nav(o, 4, "v", kStep);
  double at_12 = 0, at_14 = 0, at_16 = 0, at_9 = 0;
  for (Tick t = 0; t <= 16 * kTicksPerSecond; t += kStep) {
    const double e = (nav.Update(t, Truth(t)).p_world - Truth(t).p_world).norm();
    if (t == 9 * kTicksPerSecond) at_9 = e;
    if (t == 12 * kTicksPerSecond) at_12 = e;
    if (t == 14 * kTicksPerSecond) at_14 = e;
    if (t == 16 * kTicksPerSecond) at_16 = e;
  }
  EXPECT_EQ(at_9, 0);
  EXPECT_GT(at_12, 0);
  EXPECT_NEAR(at_14 / at_12, 2.0, 0.01);  // linear from the outage's start at 10 s
  EXPECT_EQ(at_16, 0);                    // the fix at 15 s removes the drift
  EXPECT_TRUE(nav.InOutage(FromSeconds(12)));
  EXPECT_FALSE(nav.InOutage(FromSeconds(16)));
}

TEST(NavigationTest, HeadingBiasTurnsTheAttitudeAboutTheVertical) {
  NavigationOptions o = Quiet();
  o.heading_bias_sigma_deg = 2.0;
  o.attitude_bias_tau_s = 1e6;  // constant
  Navigation nav(o, 5, "v", kStep);
  const VehicleState e = nav.Update(0, Truth(0));
  const Vec3 rpy_true = RpyFromQuat(Truth(0).q_world_body), rpy = RpyFromQuat(e.q_world_body);
  EXPECT_GT(std::abs(rpy.z() - rpy_true.z()), 1e-4);
  EXPECT_NEAR(rpy.x(), rpy_true.x(), 1e-3);
  EXPECT_NEAR(rpy.y(), rpy_true.y(), 1e-3);
}

TEST(NavigationTest, BadOptionsAreNamed) {
  NavigationOptions o;
  o.rate_hz = 0;
  EXPECT_EQ(o.Validate().message(), "navigation: rate_hz must be > 0, got 0");
  o = NavigationOptions{};
  o.dropout_every_s = 5;
  o.dropout_s = 5;
  EXPECT_FALSE(o.Validate().ok());
  o.model = NavigationOptions::Model::kTruth;
  EXPECT_TRUE(o.Validate().ok());
}

}  // namespace
}  // namespace uavtb::sim
