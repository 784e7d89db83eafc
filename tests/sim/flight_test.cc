// Closed-loop flight: the autopilot flying the composed quadrotor in MuJoCo.
// Limits are the ones the scenarios rely on (sim issue): hover, step responses,
// saturation, drag trim and path following.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "sim_test_util.h"
#include "uavtb/core/frames.h"

namespace uavtb::sim {
namespace {

using testing::FlightLog;
using testing::Fly;
using testing::SettlingTime;

double TiltDeg(const VehicleState& s) {
  const Vec3 z = s.q_world_body * Vec3::UnitZ();
  return RadToDeg(std::acos(std::clamp(z.z(), -1.0, 1.0)));
}

std::vector<double> Series(const FlightLog& log, double (*f)(const VehicleState&)) {
  std::vector<double> out;
  for (const VehicleState& s : log.state) out.push_back(f(s));
  return out;
}

class FlightTest : public testing::SimTest {
 protected:
  void SetUp() override {
    SimTest::SetUp();
    world_ = MakeWorld(SpecWith(testing::kFlatWorld));
    ASSERT_TRUE(world_);
    ASSERT_TRUE(options_.Validate().ok());
  }
  Autopilot MakeAutopilot() const { return Autopilot(QuadrotorParams(), options_); }

  std::unique_ptr<World> world_;
  AutopilotOptions options_;
};

TEST_F(FlightTest, HoverHolds30mAndMassIsNominal) {
  EXPECT_NEAR(world_->model()->body_subtreemass[world_->objects()[0].body_id], 1.3, 1e-9);
  Autopilot ap = MakeAutopilot();
  const FlightLog log = Fly(*world_, ap, 6.0);
  for (size_t i = 0; i < log.t_s.size(); ++i) {
    if (log.t_s[i] < 3.0) continue;
    ASSERT_NEAR(log.state[i].p_world.z(), 30.0, 0.1) << "t = " << log.t_s[i];
    ASSERT_LT(log.state[i].p_world.head<2>().norm(), 0.1);
  }
}

// The velocity integrator is what holds position against a steady wind the
// autopilot does not know about (its drag feed-forward assumes still air).
TEST_F(FlightTest, HoverHoldsPositionInSteadyWind) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  WindOptions wind;
  wind.mean_world = Vec3(4.0, -2.0, 0.0);
  wind.gust_sigma_xy = 0.3;
  wind.gust_sigma_z = 0.1;
  spec.wind = wind;
  spec.seed = 7;
  auto world = MakeWorld(spec);
  ASSERT_TRUE(world);
  Autopilot ap = MakeAutopilot();
  const FlightLog log = Fly(*world, ap, 20.0);
  double max_error_late = 0.0;
  for (size_t i = 0; i < log.t_s.size(); ++i) {
    if (log.t_s[i] > 10.0) {
      max_error_late = std::max(max_error_late, (log.state[i].p_world - Vec3(0, 0, 30)).norm());
    }
  }
  RecordProperty("max_error_m", std::to_string(max_error_late));
  EXPECT_LT(max_error_late, 0.5);
}

TEST_F(FlightTest, HorizontalPositionStep) {
  Autopilot ap = MakeAutopilot();
  ap.SetPositionSetpoint(Vec3(5, 0, 30), 0.0);
  const FlightLog log = Fly(*world_, ap, 10.0);
  const auto x = Series(log, [](const VehicleState& s) { return s.p_world.x(); });
  const double overshoot = *std::max_element(x.begin(), x.end()) - 5.0;
  const double settle = SettlingTime(log.t_s, x, 5.0, 0.05 * 5.0);
  RecordProperty("overshoot_m", std::to_string(overshoot));
  RecordProperty("settling_s", std::to_string(settle));
  EXPECT_LT(overshoot, 0.1 * 5.0);
  EXPECT_LT(settle, 6.0);
  EXPECT_NEAR(log.state.back().p_world.z(), 30.0, 0.1);
}

TEST_F(FlightTest, AltitudeStep) {
  Autopilot ap = MakeAutopilot();
  ap.SetPositionSetpoint(Vec3(0, 0, 33), 0.0);
  const FlightLog log = Fly(*world_, ap, 8.0);
  const auto z = Series(log, [](const VehicleState& s) { return s.p_world.z(); });
  const double overshoot = *std::max_element(z.begin(), z.end()) - 33.0;
  RecordProperty("overshoot_m", std::to_string(overshoot));
  EXPECT_LT(overshoot, 0.1 * 3.0);
  EXPECT_LT(SettlingTime(log.t_s, z, 33.0, 0.05 * 3.0), 6.0);
}

TEST_F(FlightTest, VelocitySetpointReachedQuickly) {
  Autopilot ap = MakeAutopilot();
  ap.SetVelocitySetpoint(Vec3(6, 0, 0), 0.0);
  const FlightLog log = Fly(*world_, ap, 8.0);
  const auto vx = Series(log, [](const VehicleState& s) { return s.v_world.x(); });
  const double settle = SettlingTime(log.t_s, vx, 6.0, 0.6);
  RecordProperty("settling_s", std::to_string(settle));
  EXPECT_LT(settle, 3.0);
  EXPECT_NEAR(vx.back(), 6.0, 0.1);
  EXPECT_NEAR(log.state.back().p_world.z(), 30.0, 0.2);
}

TEST_F(FlightTest, YawStep) {
  Autopilot ap = MakeAutopilot();
  ap.SetPositionSetpoint(Vec3(0, 0, 30), DegToRad(90));
  const FlightLog log = Fly(*world_, ap, 6.0);
  const auto yaw =
      Series(log, [](const VehicleState& s) { return RadToDeg(YawOf(s.q_world_body)); });
  const double overshoot = *std::max_element(yaw.begin(), yaw.end()) - 90.0;
  const double settle = SettlingTime(log.t_s, yaw, 90.0, 0.05 * 90.0);
  RecordProperty("overshoot_deg", std::to_string(overshoot));
  RecordProperty("settling_s", std::to_string(settle));
  EXPECT_LT(overshoot, 10.0);
  EXPECT_LT(settle, 3.0);
  // The yaw manoeuvre does not disturb the hover.
  for (const VehicleState& s : log.state) ASSERT_LT((s.p_world - Vec3(0, 0, 30)).norm(), 0.3);
}

TEST_F(FlightTest, HugeStepRespectsSpeedAndTiltLimits) {
  Autopilot ap = MakeAutopilot();
  ap.SetPositionSetpoint(Vec3(150, -100, 40), 0.0);
  const FlightLog log = Fly(*world_, ap, 25.0);
  double max_speed = 0.0, max_tilt = 0.0, max_vz = 0.0, max_yaw = 0.0;
  for (const VehicleState& s : log.state) {
    max_yaw = std::max(max_yaw, std::abs(YawOf(s.q_world_body)));
    max_speed = std::max(max_speed, s.v_world.head<2>().norm());
    max_vz = std::max(max_vz, std::abs(s.v_world.z()));
    max_tilt = std::max(max_tilt, TiltDeg(s));
  }
  RecordProperty("max_speed_mps", std::to_string(max_speed));
  RecordProperty("max_tilt_deg", std::to_string(max_tilt));
  EXPECT_LE(max_speed, 1.05 * options_.max_speed_xy);
  EXPECT_GT(max_speed, 0.9 * options_.max_speed_xy) << "the limit, not the gains, set the speed";
  EXPECT_LE(max_vz, 1.05 * options_.max_speed_z);
  EXPECT_LE(max_tilt, options_.max_tilt_deg + 5.0);
  // Leaning sideways to the heading must not turn the heading.
  EXPECT_LT(RadToDeg(max_yaw), 5.0);
  EXPECT_LT((log.state.back().p_world - Vec3(150, -100, 40)).norm(), 0.5);
}

// In steady level flight the thrust tilts forward just enough for its
// horizontal part to balance the drag: tan(tilt) = F_drag / (m g).
TEST_F(FlightTest, SteadyTiltBalancesDrag) {
  Autopilot ap = MakeAutopilot();
  ap.SetVelocitySetpoint(Vec3(6, 0, 0), 0.0);
  const FlightLog log = Fly(*world_, ap, 10.0);
  const VehicleState& s = log.state.back();
  ASSERT_NEAR(s.v_world.x(), 6.0, 0.1);
  const QuadrotorParams p;
  const double v = s.v_world.norm();
  const double drag_n = p.drag_linear * v + p.drag_quadratic * v * v;
  const double expected_deg = RadToDeg(std::atan(drag_n / (p.mass_kg * 9.81)));
  const double tilt_deg = TiltDeg(s);
  RecordProperty("tilt_deg", std::to_string(tilt_deg));
  EXPECT_GT(tilt_deg, 3.0);
  EXPECT_NEAR(tilt_deg, expected_deg, 0.1 * expected_deg);
  // Forward flight pitches the nose down (thrust axis leans towards +x).
  EXPECT_GT((s.q_world_body * Vec3::UnitZ()).x(), 0.0);
}

TEST_F(FlightTest, PathWithA40DegreeTurnAtCruiseSpeed) {
  Autopilot ap = MakeAutopilot();
  const double turn = DegToRad(40);
  const Vec3 corner(80, 0, 30);
  const Vec3 end = corner + 80.0 * Vec3(std::cos(turn), std::sin(turn), 0);
  ap.SetPath({{corner, 6.0}, {end, 6.0}});
  double corner_passed_s = -1.0;
  const FlightLog log = Fly(*world_, ap, 40.0, [&](double t_s) {
    if (corner_passed_s < 0.0 && ap.active_waypoint() == 1) corner_passed_s = t_s;
  });
  ASSERT_GT(corner_passed_s, 0.0);
  EXPECT_EQ(ap.active_waypoint(), 2);
  EXPECT_LT((log.state.back().p_world - end).norm(), 0.5);
  double min_speed = 1e9, max_speed = 0.0, max_cross_m = 0.0;
  double max_yaw_err_leg1 = 0.0, max_yaw_err_leg2 = 0.0;
  for (size_t i = 0; i < log.t_s.size(); ++i) {
    const VehicleState& s = log.state[i];
    const double along_leg2 = (s.p_world - corner).dot(end - corner) / 80.0;
    // Cruise: from 4 s after the start until 15 m before the end.
    if (log.t_s[i] > 4.0 && along_leg2 < 65.0) {
      min_speed = std::min(min_speed, s.v_world.norm());
      max_speed = std::max(max_speed, s.v_world.norm());
    }
    const double yaw = YawOf(s.q_world_body);
    if (log.t_s[i] < corner_passed_s - 1.0) {
      max_yaw_err_leg1 = std::max(max_yaw_err_leg1, std::abs(yaw));
      max_cross_m = std::max(max_cross_m, std::abs(s.p_world.y()));
    }
    if (log.t_s[i] > corner_passed_s + 3.0 && along_leg2 < 70.0) {
      max_yaw_err_leg2 = std::max(max_yaw_err_leg2, std::abs(WrapAngle(yaw - turn)));
    }
  }
  RecordProperty("min_speed_mps", std::to_string(min_speed));
  RecordProperty("max_speed_mps", std::to_string(max_speed));
  EXPECT_GT(min_speed, 5.4);
  EXPECT_LT(max_speed, 6.6);
  EXPECT_LT(RadToDeg(max_yaw_err_leg1), 1.0);
  EXPECT_LT(RadToDeg(max_yaw_err_leg2), 3.0);
  EXPECT_LT(max_cross_m, 0.3);
}

}  // namespace
}  // namespace uavtb::sim
