#include "uavtb/perception/track/leader_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/flight_scenario.h"
#include "uavtb/core/frames.h"

namespace uavtb::perception {
namespace {

using testing::Flight;
using testing::FollowerCamera;

constexpr Tick kFramePeriod = 66'000;  // 15 Hz rounded to the 2 ms physics step

struct ErrorStats {
  double max_lateral_m = 0, max_range_m = 0;
  double sum_sq_lateral = 0, sum_sq_range = 0;
  int n = 0;
  void Add(const Vec3& est, const Vec3& truth, const Vec3& p_world_cam) {
    const Vec3 los = (truth - p_world_cam).normalized();
    const Vec3 err = est - truth;
    const double range = err.dot(los);
    const double lateral = (err - range * los).norm();
    max_lateral_m = std::max(max_lateral_m, lateral);
    max_range_m = std::max(max_range_m, std::abs(range));
    sum_sq_lateral += lateral * lateral;
    sum_sq_range += range * range;
    ++n;
  }
  double rms_lateral() const { return std::sqrt(sum_sq_lateral / n); }
  double rms_range() const { return std::sqrt(sum_sq_range / n); }
};

Vec3 CameraCentre(const render::CameraModel& cam, const VehicleState& ego) {
  return ego.p_world + ego.q_world_body * cam.p_body_cam();
}

struct FlightStats {
  ErrorStats straight, all;  // position errors after 3 s: before the turn, whole run
  double max_heading_err_deg = 0, max_speed_err = 0, rms_speed_err = 0;  // 3 s after the turn
};

// Runs the tracker over the synthetic flight with dithered, quantised
// detections of the projected rotor discs.
FlightStats RunFlight(const LeaderTrackerOptions& options) {
  const Flight flight;
  const render::CameraModel cam = FollowerCamera();
  LeaderTracker tracker(options);
  Rng rng(7, "test.tracker", "flight");
  FlightStats st;
  double sum_sq_speed_err = 0;
  int n_after_turn = 0;
  for (Tick t = 0; t <= FromSeconds(20.0); t += kFramePeriod) {
    const double t_s = ToSeconds(t);
    const testing::LeaderTruth truth = flight.Leader(t_s);
    const VehicleState ego = flight.Follower(t_s);
    const std::optional<Vec4> ext = testing::ProjectedExtent(truth, cam, ego);
    EXPECT_TRUE(ext.has_value());
    if (!ext) break;
    const LeaderEstimate est =
        tracker.Update({testing::QuantisedDetection(*ext, rng)}, cam, ego, t);
    EXPECT_EQ(est.state, TrackState::kTracked) << "t=" << t_s;
    if (t_s < 3.0) continue;
    const Vec3 p_world_cam = CameraCentre(cam, ego);
    st.all.Add(est.p_world, truth.p_world, p_world_cam);
    if (t_s < testing::FlightOptions{}.turn_start_s) {
      st.straight.Add(est.p_world, truth.p_world, p_world_cam);
    }
    if (t_s > flight.turn_end_s() + 3.0) {
      st.max_heading_err_deg = std::max(
          st.max_heading_err_deg, std::abs(RadToDeg(WrapAngle(est.heading_rad - truth.yaw_rad))));
      const double speed_err = (est.v_world - truth.v_world).norm();
      st.max_speed_err = std::max(st.max_speed_err, speed_err);
      sum_sq_speed_err += speed_err * speed_err;
      ++n_after_turn;
    }
  }
  st.rms_speed_err = std::sqrt(sum_sq_speed_err / std::max(n_after_turn, 1));
  std::printf("straight: lateral rms %.3f max %.3f m, range rms %.3f max %.3f m\n",
              st.straight.rms_lateral(), st.straight.max_lateral_m, st.straight.rms_range(),
              st.straight.max_range_m);
  std::printf("whole run: lateral rms %.3f max %.3f m, range rms %.3f max %.3f m\n",
              st.all.rms_lateral(), st.all.max_lateral_m, st.all.rms_range(), st.all.max_range_m);
  std::printf("after the turn: heading max %.2f deg, velocity rms %.3f max %.3f m/s\n",
              st.max_heading_err_deg, st.rms_speed_err, st.max_speed_err);
  return st;
}

TEST(LeaderTrackerTest, ConvergesOnProjectedLeaderThroughATurn) {
  const FlightStats st = RunFlight({});
  EXPECT_LT(st.straight.max_lateral_m, 0.5);
  EXPECT_LT(st.straight.max_range_m, 1.5);
  EXPECT_LT(st.all.max_lateral_m, 0.5);
  // Through the turn the lagging follower sees the leader at up to ~17°
  // aspect, ~10 % wider than from behind, which the constant span reads as
  // closer.
  EXPECT_LT(st.all.max_range_m, 3.5);
  EXPECT_LT(st.max_heading_err_deg, 3.0);
  EXPECT_LT(st.rms_speed_err, 0.35);
  EXPECT_LT(st.max_speed_err, 1.0);
}

TEST(LeaderTrackerTest, AspectModelKeepsRangeThroughTheTurn) {
  LeaderTrackerOptions opt;
  opt.quad_x_aspect = true;
  const FlightStats st = RunFlight(opt);
  EXPECT_LT(st.all.max_lateral_m, 0.5);
  EXPECT_LT(st.all.max_range_m, 1.5);
  EXPECT_LT(st.max_heading_err_deg, 3.0);
}

// A hovering follower looking at a hovering leader 20 m ahead.
struct StaticScene {
  render::CameraModel cam = FollowerCamera();
  VehicleState ego;
  testing::LeaderTruth leader{Vec3(20, 0, 30), Vec3::Zero(), 0.0};
  StaticScene() { ego.p_world = Vec3(0, 0, 30); }
  Detection Detect(Rng& rng) const {
    return testing::QuantisedDetection(*testing::ProjectedExtent(leader, cam, ego), rng);
  }
};

TEST(LeaderTrackerTest, CoastsThenLosesExactlyAtCoastTime) {
  const StaticScene scene;
  LeaderTrackerOptions opt;
  opt.coast_s = 0.99;  // = 15 frame periods: the boundary lands on a frame
  LeaderTracker tracker(opt);
  Rng rng(1, "test.tracker", "coast");
  Tick t = 0;
  for (int i = 0; i < 10; ++i, t += kFramePeriod) {
    EXPECT_EQ(tracker.Update({scene.Detect(rng)}, scene.cam, scene.ego, t).state,
              TrackState::kTracked);
  }
  const Tick last_seen = t - kFramePeriod;
  for (int k = 1; k <= 15; ++k) {
    const LeaderEstimate est =
        tracker.Update({}, scene.cam, scene.ego, last_seen + k * kFramePeriod);
    EXPECT_EQ(est.state, TrackState::kCoasting) << "frame " << k << " after the last detection";
    EXPECT_FALSE(est.has_measurement);
  }
  EXPECT_EQ(tracker.Update({}, scene.cam, scene.ego, last_seen + 16 * kFramePeriod).state,
            TrackState::kLost);
  EXPECT_EQ(tracker.Update({}, scene.cam, scene.ego, last_seen + 17 * kFramePeriod).state,
            TrackState::kLost);
}

TEST(LeaderTrackerTest, ReinitialisesAfterLost) {
  StaticScene scene;
  LeaderTracker tracker({});
  Rng rng(2, "test.tracker", "reinit");
  Tick t = 0;
  for (int i = 0; i < 30; ++i, t += kFramePeriod)
    tracker.Update({scene.Detect(rng)}, scene.cam, scene.ego, t);
  for (int i = 0; i < 20; ++i, t += kFramePeriod) tracker.Update({}, scene.cam, scene.ego, t);
  ASSERT_EQ(tracker.Update({}, scene.cam, scene.ego, t).state, TrackState::kLost);
  t += kFramePeriod;
  // The leader reappears far from where it was lost, outside any old gate
  // (nearly head-on, so its aspect and hence its span are as assumed).
  scene.leader.p_world = Vec3(32, 1, 31);
  const LeaderEstimate est = tracker.Update({scene.Detect(rng)}, scene.cam, scene.ego, t);
  EXPECT_EQ(est.state, TrackState::kTracked);
  EXPECT_TRUE(est.has_measurement);
  EXPECT_LT((est.p_world - scene.leader.p_world).norm(), 2.5);
  EXPECT_LT(est.v_world.norm(), 1e-9);
}

TEST(LeaderTrackerTest, GateRejectsOutlier) {
  const StaticScene scene;
  LeaderTracker tracker({});
  Rng rng(3, "test.tracker", "gate");
  Tick t = 0;
  for (int i = 0; i < 30; ++i, t += kFramePeriod)
    tracker.Update({scene.Detect(rng)}, scene.cam, scene.ego, t);
  // A larger blob elsewhere in the image: the true leader is still chosen.
  Detection outlier;
  outlier.box = cv::Rect2d(100, 300, 20, 8);
  outlier.area_px = 120;
  LeaderEstimate est = tracker.Update({outlier, scene.Detect(rng)}, scene.cam, scene.ego, t);
  EXPECT_EQ(est.state, TrackState::kTracked);
  EXPECT_NEAR(est.detection.box.x, scene.Detect(rng).box.x, 1.0);
  EXPECT_LT((est.p_world - scene.leader.p_world).norm(), 1.5);
  // The outlier alone is not associated: the track coasts on its prediction.
  t += kFramePeriod;
  const Vec3 before = est.p_world;
  est = tracker.Update({outlier}, scene.cam, scene.ego, t);
  EXPECT_EQ(est.state, TrackState::kCoasting);
  EXPECT_FALSE(est.has_measurement);
  EXPECT_LT((est.p_world - before).norm(), 0.2);
}

TEST(LeaderTrackerTest, StartsFromLargestDetection) {
  const StaticScene scene;
  LeaderTracker tracker({});
  Rng rng(4, "test.tracker", "init");
  Detection speck;
  speck.box = cv::Rect2d(50, 50, 3, 2);
  speck.area_px = 5;
  const LeaderEstimate est = tracker.Update({speck, scene.Detect(rng)}, scene.cam, scene.ego, 0);
  EXPECT_EQ(est.state, TrackState::kTracked);
  EXPECT_LT((est.p_world - scene.leader.p_world).norm(), 2.5);
  EXPECT_NEAR(est.range_m, 20.0 - 0.15, 2.5);
}

TEST(LeaderTrackerTest, NarrowDetectionStartsNoTrackButUpdatesBearing) {
  const StaticScene scene;
  LeaderTracker tracker({});
  Detection sliver;  // an edge-on leader: 2 px, which would read as ~120 m
  sliver.box = cv::Rect2d(318.5, 238.5, 2, 1);
  sliver.area_px = 3;
  EXPECT_EQ(tracker.Update({sliver}, scene.cam, scene.ego, 0).state, TrackState::kLost);

  Rng rng(5, "test.tracker", "narrow");
  Tick t = 0;
  for (int i = 0; i < 30; ++i, t += kFramePeriod) {
    tracker.Update({scene.Detect(rng)}, scene.cam, scene.ego, t);
  }
  const LeaderEstimate est = tracker.Update({sliver}, scene.cam, scene.ego, t);
  EXPECT_EQ(est.state, TrackState::kTracked);
  EXPECT_NEAR(est.range_m, 20.0 - 0.15, 1.0);  // range kept, not 120 m
}

TEST(LeaderTrackerTest, NothingSeenIsLost) {
  const StaticScene scene;
  LeaderTracker tracker({});
  const LeaderEstimate est = tracker.Update({}, scene.cam, scene.ego, 0);
  EXPECT_EQ(est.state, TrackState::kLost);
  EXPECT_FALSE(est.has_measurement);
}

TEST(LeaderTrackerTest, ValidateNamesTheBadKey) {
  EXPECT_TRUE(LeaderTrackerOptions{}.Validate().ok());
  LeaderTrackerOptions o;
  o.leader_span_m = 0;
  EXPECT_NE(o.Validate().message().find("leader_span_m"), std::string::npos);
  o = {};
  o.coast_s = -1;
  EXPECT_NE(o.Validate().message().find("coast_s"), std::string::npos);
  o = {};
  o.gate_sigma = 0;
  EXPECT_NE(o.Validate().message().find("gate_sigma"), std::string::npos);
  o = {};
  o.quad_x_aspect = true;
  o.leader_rotor_radius_m = 0.3;
  EXPECT_NE(o.Validate().message().find("leader_rotor_radius_m"), std::string::npos);
  o.quad_x_aspect = false;
  EXPECT_TRUE(o.Validate().ok());
}

}  // namespace
}  // namespace uavtb::perception
