#include "uavtb/control/leader_select.h"

#include <gtest/gtest.h>

namespace uavtb::control {
namespace {

using perception::LeaderEstimate;
using perception::TrackState;

LeaderEstimate In(TrackState s, double x) {
  LeaderEstimate e;
  e.state = s;
  e.p_world = Vec3(x, 0, 0);
  return e;
}

TEST(LeaderSelectTest, BothPrefersFreshInformation) {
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

}  // namespace
}  // namespace uavtb::control
