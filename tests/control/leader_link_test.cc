#include <gtest/gtest.h>

#include <cmath>

#include "uavtb/control/leader_select.h"
#include "uavtb/control/radio_link.h"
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

TEST(LeaderLinkTest, MessagesCarryTheNavigationStateWithBoundedNoise) {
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

TEST(LeaderLinkTest, SameSeedSameMessagesOtherInstanceOtherNoise) {
  RadioOptions opt;
  RadioLink a(opt, 1, "leader/f1"), b(opt, 1, "leader/f1"), c(opt, 1, "leader/f2");
  const RadioMessage ma = a.Send(0, Leader()), mb = b.Send(0, Leader()), mc = c.Send(0, Leader());
  EXPECT_EQ(ma.p_world, mb.p_world);
  EXPECT_NE(ma.p_world, mc.p_world);
}

TEST(LeaderLinkTest, ScheduledDropoutsCoverTheirIntervals) {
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

TEST(LeaderLinkTest, EstimateStateFollowsTheMessageAge) {
  RadioOptions opt;  // fresh 0.5 s, coast 2 s
  RadioMessage m;
  m.stamp = FromSeconds(10);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(10.4)).state, TrackState::kTracked);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(11.0)).state, TrackState::kCoasting);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(12.5)).state, TrackState::kLost);
  EXPECT_EQ(RadioEstimate(opt, m, FromSeconds(10.4)).stamp, m.stamp);
}

LeaderEstimate In(TrackState s, double x) {
  LeaderEstimate e;
  e.state = s;
  e.p_world = Vec3(x, 0, 0);
  return e;
}

TEST(LeaderLinkTest, BothPrefersFreshInformation) {
  const auto vision_tracked = In(TrackState::kTracked, 1),
             vision_coasting = In(TrackState::kCoasting, 2);
  const auto radio_tracked = In(TrackState::kTracked, 3),
             radio_coasting = In(TrackState::kCoasting, 4);
  EXPECT_EQ(SelectLeader(LeaderSource::kBoth, vision_tracked, radio_tracked).p_world.x(), 1);
  EXPECT_EQ(SelectLeader(LeaderSource::kBoth, vision_coasting, radio_tracked).p_world.x(), 3);
  EXPECT_EQ(SelectLeader(LeaderSource::kBoth, vision_coasting, radio_coasting).p_world.x(), 2);
  EXPECT_EQ(SelectLeader(LeaderSource::kBoth, std::nullopt, radio_coasting).p_world.x(), 4);
  EXPECT_EQ(SelectLeader(LeaderSource::kBoth, std::nullopt, std::nullopt).state, TrackState::kLost);
  EXPECT_EQ(SelectLeader(LeaderSource::kVision, std::nullopt, radio_tracked).state,
            TrackState::kLost);
  EXPECT_EQ(SelectLeader(LeaderSource::kRadio, vision_tracked, radio_coasting).p_world.x(), 4);
}

TEST(LeaderLinkTest, BadOptionsAreNamed) {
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
