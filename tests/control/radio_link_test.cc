#include "uavtb/control/radio_link.h"

#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/core/frames.h"

namespace uavtb::control {
namespace {

using perception::LeaderEstimate;
using perception::TrackState;

VehicleState Leader() {
  VehicleState s;
  s.p_world = Vec3(100, 50, 30);
  s.v_world = Vec3(0, 6, 0);
  s.q_world_body = QuatFromRpy(0, 0, kPi / 2);
  return s;
}

TEST(RadioLinkTest, MessagesCarryTheNavigationStateWithBoundedNoise) {
  RadioOptions opt;
  RadioLink link(opt, 7, "leader/follower");
  double sum = 0, sum_sq = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const RadioMessage m = link.Send(FromSeconds(0.2 * k), Leader());
    const double e = m.p_world.x() - 100;
    sum += e;
    sum_sq += e * e;
    EXPECT_NEAR(m.heading_rad, kPi / 2, 0.2);
  }
  // White 0.2 m plus a 0.5 m Gauss-Markov bias (30 s): about 0.54 m RMS.
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_GT(rms, 0.25);
  EXPECT_LT(rms, 1.2);
  EXPECT_LT(std::abs(sum / n), 0.6);
}

TEST(RadioLinkTest, SameSeedSameMessagesOtherInstanceOtherNoise) {
  RadioOptions opt;
  RadioLink a(opt, 1, "leader/f1"), b(opt, 1, "leader/f1"), c(opt, 1, "leader/f2");
  const RadioMessage ma = a.Send(0, Leader()), mb = b.Send(0, Leader()), mc = c.Send(0, Leader());
  EXPECT_EQ(ma.p_world, mb.p_world);
  EXPECT_NE(ma.p_world, mc.p_world);
}

TEST(RadioLinkTest, ScheduledDropoutsCoverTheirIntervals) {
  RadioOptions opt;
  opt.dropout_every_s = 10;
  opt.dropout_s = 1;
  opt.dropout_start_s = 5;
  const RadioLink link(opt, 1, "x");
  EXPECT_FALSE(link.InDropout(FromSeconds(4.9)));
  EXPECT_TRUE(link.InDropout(FromSeconds(5.0)));
  EXPECT_TRUE(link.InDropout(FromSeconds(5.9)));
  EXPECT_FALSE(link.InDropout(FromSeconds(6.0)));
  EXPECT_TRUE(link.InDropout(FromSeconds(15.5)));
}

TEST(RadioLinkTest, EstimateStateFollowsTheMessageAge) {
  RadioOptions opt;  // fresh 0.5 s, coast 2 s
  RadioMessage m;
  m.stamp = FromSeconds(10);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(10.4)).state, TrackState::kTracked);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(11.0)).state, TrackState::kCoasting);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(12.5)).state, TrackState::kLost);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(10.4)).stamp, m.stamp);
}

TEST(RadioLinkTest, BadOptionsAreNamed) {
  RadioOptions opt;
  EXPECT_TRUE(opt.Validate().ok());
  opt.rate_hz = 0;
  EXPECT_NE(opt.Validate().message().find("rate_hz"), std::string::npos);
  opt = {};
  opt.dropout_every_s = 1;
  opt.dropout_s = 1;
  EXPECT_NE(opt.Validate().message().find("dropout_s"), std::string::npos);
  opt = {};
  opt.coast_s = 0.1;
  EXPECT_NE(opt.Validate().message().find("coast_s"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::control
