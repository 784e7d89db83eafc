// World mechanics without the autopilot: state frames, motor lag, drag,
// command clamping and warning routing.
#include <mujoco/mujoco.h>

#include <cmath>

#include "sim_test_util.h"
#include "uavtb/core/frames.h"
#include "uavtb/core/log.h"
#include "uavtb/sim/wind.h"

namespace uavtb::sim {
namespace {

using testing::SimTest;

// Free-joint velocities: TrueState reports v in the world frame and w in the
// body frame. Checked against finite differences of the pose, with an
// orientation for which the two frames differ.
TEST_F(SimTest, EgoStateVelocityFramesMatchThePoseDerivative) {
  auto world = MakeWorld(SpecWith(testing::kZeroGravityWorld));
  ASSERT_TRUE(world);
  world->SetMotorCommands(0, {0, 0, 0, 0});
  for (int i = 0; i < 30; ++i) world->Step();  // let the spawn thrust decay
  mjData* d = world->data();
  const Quat q0 = QuatFromRpy(0.4, -0.3, 1.2);
  const Vec3 v_world(1.0, -2.0, 0.5), w_body(0.3, -0.5, 0.8);
  for (int i = 0; i < 3; ++i) {
    d->qvel[i] = v_world[i];
    d->qvel[3 + i] = w_body[i];
  }
  d->qpos[3] = q0.w();
  d->qpos[4] = q0.x();
  d->qpos[5] = q0.y();
  d->qpos[6] = q0.z();
  const VehicleState before = world->TrueState(0);
  EXPECT_NEAR((before.v_world - v_world).norm(), 0.0, 1e-12);
  EXPECT_NEAR((before.w_body - w_body).norm(), 0.0, 1e-12);
  world->Step();
  const VehicleState after = world->TrueState(0);
  const double dt = ToSeconds(world->timestep());
  // q1 = q0 * exp(w_body dt): the increment is a body-frame rotation.
  const Eigen::AngleAxisd increment(before.q_world_body.conjugate() * after.q_world_body);
  const Vec3 w_fd_body = increment.axis() * increment.angle() / dt;
  EXPECT_NEAR((w_fd_body - w_body).norm(), 0.0, 0.02);
  EXPECT_GT((q0 * w_body - w_body).norm(), 0.3) << "frames must differ for the test to bite";
  // Drag slows the vehicle a little within one step; the direction is world.
  const Vec3 v_fd = (after.p_world - before.p_world) / dt;
  EXPECT_NEAR((v_fd - v_world).norm(), 0.0, 0.01);
  // Ground truth pose agrees with the ego state after Step.
  EXPECT_NEAR((world->ObjectPosition(1) - after.p_world).norm(), 0.0, 1e-12);
  EXPECT_NEAR(world->ObjectOrientation(1).angularDistance(after.q_world_body), 0.0, 1e-9);
}

TEST_F(SimTest, MotorLagReaches63PercentAfterTau) {
  auto world = MakeWorld(SpecWith(testing::kFlatWorld));
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const mjData* d = world->data();
  const QuadrotorParams p;
  const int act = 0 - (m->nu - m->na);  // 2.2.2: stateful actuators last
  ASSERT_EQ(m->nu, m->na);
  const double t0_n = d->act[act];  // spawned in hover
  EXPECT_NEAR(t0_n, p.mass_kg * 9.81 / 4.0, 1e-9);
  const double t1_n = 7.0;
  double t63_s = -1.0;
  for (int i = 0; i < 100 && t63_s < 0.0; ++i) {
    world->SetMotorCommands(0, {t1_n, t1_n, t1_n, t1_n});
    world->Step();
    if (d->act[act] >= t0_n + 0.632 * (t1_n - t0_n)) t63_s = ToSeconds(world->time());
  }
  EXPECT_NEAR(t63_s, p.motor_tau_s, 0.2 * p.motor_tau_s);
  // The lagged thrust is the actuator force along the rotor axis.
  world->Step();
  EXPECT_NEAR(d->actuator_force[0], d->act[act], 0.2);
}

TEST_F(SimTest, MotorCommandsAreClampedToTheThrustRange) {
  auto world = MakeWorld(SpecWith(testing::kFlatWorld));
  ASSERT_TRUE(world);
  world->SetMotorCommands(0, {100.0, -3.0, std::nan(""), 2.0});
  const mjData* d = world->data();
  EXPECT_DOUBLE_EQ(d->ctrl[0], QuadrotorParams().thrust_max_n);
  EXPECT_DOUBLE_EQ(d->ctrl[1], 0.0);
  EXPECT_DOUBLE_EQ(d->ctrl[2], 0.0);
  EXPECT_DOUBLE_EQ(d->ctrl[3], 2.0);
}

// With rotors off and no gravity, only the drag decelerates the vehicle:
// m dv/dt = -(c1 + c2 |v|) v.
TEST_F(SimTest, DragDeceleratesAsModelled) {
  auto world = MakeWorld(SpecWith(testing::kZeroGravityWorld));
  ASSERT_TRUE(world);
  world->SetMotorCommands(0, {0, 0, 0, 0});
  for (int i = 0; i < 50; ++i) world->Step();
  mjData* d = world->data();
  d->qvel[0] = 10.0;
  d->qvel[1] = 0.0;
  d->qvel[2] = 0.0;
  const QuadrotorParams p;
  const double v0 = 10.0;
  const double t_s = 1.0;
  const int steps = static_cast<int>(t_s / ToSeconds(world->timestep()));
  for (int i = 0; i < steps; ++i) world->Step();
  // Closed form of v' = -(a + b v) v / m: v(t) = a v0 / ((a + b v0) e^{a t/m} - b v0).
  const double a = p.drag_linear, b = p.drag_quadratic;
  const double v_expected = a * v0 / ((a + b * v0) * std::exp(a * t_s / p.mass_kg) - b * v0);
  EXPECT_NEAR(world->TrueState(0).v_world.x(), v_expected, 0.02);
  EXPECT_LT(v_expected, 8.0) << "drag must be strong enough to matter";
}

// A steady wind drags a free body along until it moves with the air: the
// drag acts on the air-relative velocity u = v - w, m du/dt = -(c1 + c2|u|) u.
TEST_F(SimTest, MeanWindDragsAFreeBodyAlong) {
  WorldSpec spec = SpecWith(testing::kZeroGravityWorld);
  WindOptions calm_gusts;
  calm_gusts.mean_world = Vec3(4.0, 0.0, 0.0);
  calm_gusts.gust_sigma_xy = calm_gusts.gust_sigma_z = 0.0;
  spec.wind = calm_gusts;
  auto world = MakeWorld(spec);
  ASSERT_TRUE(world);
  world->SetMotorCommands(0, {0, 0, 0, 0});
  const QuadrotorParams p;
  const double t_s = 2.0, u0 = 4.0;  // air speed relative to the body at rest
  while (ToSeconds(world->time()) < t_s - 1e-9) world->Step();
  const double a = p.drag_linear, b = p.drag_quadratic;
  const double u = a * u0 / ((a + b * u0) * std::exp(a * t_s / p.mass_kg) - b * u0);
  EXPECT_NEAR(world->TrueState(0).v_world.x(), 4.0 - u, 0.02);
  EXPECT_NEAR((world->wind_world() - calm_gusts.mean_world).norm(), 0.0, 1e-12);
}

TEST(WindModelTest, GustsAreSeededWithTheConfiguredSpread) {
  WindOptions options;
  options.mean_world = Vec3(1.0, 0.0, 0.0);
  WindModel a(options, 42), b(options, 42), c(options, 43);
  Vec3 sum = Vec3::Zero(), sum_sq = Vec3::Zero();
  bool differs = false;
  const int n = 200000;  // 400 s at 2 ms: over 100 correlation times
  for (int i = 0; i < n; ++i) {
    const Vec3 wa = a.Step(0.002);
    ASSERT_EQ(wa, b.Step(0.002));
    differs |= wa != c.Step(0.002);
    sum += wa;
    sum_sq += wa.cwiseProduct(wa);
  }
  EXPECT_TRUE(differs);
  const Vec3 mean = sum / n;
  const Vec3 sigma = (sum_sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  EXPECT_NEAR(mean.x(), 1.0, 0.15);
  EXPECT_NEAR(sigma.x(), options.gust_sigma_xy, 0.15);
  EXPECT_NEAR(sigma.z(), options.gust_sigma_z, 0.06);
}

// Save, step ahead, restore: the run continues exactly as if the look-ahead
// never happened, wind stream included (sub-frame renders rely on it).
TEST_F(SimTest, SnapshotRestoreLeavesTheRunUnchanged) {
  WorldSpec spec = SpecWith(testing::kZeroGravityWorld);
  spec.wind = WindOptions{};  // gusts: the wind stream must be restored too
  spec.seed = 7;
  auto a = MakeWorld(spec), b = MakeWorld(spec);
  ASSERT_TRUE(a && b);
  for (auto* w : {a.get(), b.get()}) w->SetMotorCommands(0, {3, 3.2, 3.1, 2.9});
  for (int i = 0; i < 50; ++i) {
    a->Step();
    b->Step();
  }
  World::Snapshot snapshot;
  a->Save(snapshot);
  a->SetVisible(1, false);
  a->SetMotorCommands(0, {8, 8, 8, 8});
  for (int i = 0; i < 25; ++i) a->Step();
  EXPECT_NE(a->TrueState(0).p_world, b->TrueState(0).p_world);
  a->Restore(snapshot);
  EXPECT_EQ(a->time(), b->time());
  EXPECT_TRUE(a->visible(1));
  for (int i = 0; i < 100; ++i) {
    a->Step();
    b->Step();
  }
  const mjModel* m = a->model();
  for (int i = 0; i < m->nq; ++i) ASSERT_EQ(a->data()->qpos[i], b->data()->qpos[i]) << i;
  for (int i = 0; i < m->nv; ++i) ASSERT_EQ(a->data()->qvel[i], b->data()->qvel[i]) << i;
  for (int i = 0; i < m->na; ++i) ASSERT_EQ(a->data()->act[i], b->data()->act[i]) << i;
  EXPECT_EQ(a->wind_world(), b->wind_world());
}

TEST_F(SimTest, HoverThrustHoldsAnUncontrolledSpawnBriefly) {
  // Spawned in trimmed hover, the vehicle does not drop while the autopilot
  // has not yet run (here: never; 0.2 s of open loop).
  auto world = MakeWorld(SpecWith(testing::kFlatWorld));
  ASSERT_TRUE(world);
  for (int i = 0; i < 100; ++i) world->Step();
  EXPECT_NEAR(world->TrueState(0).p_world.z(), 30.0, 1e-3);
}

TEST(MujocoWarningTest, WarningsAreCountedAndLogged) {
  // A World installs the handler; then any MuJoCo warning reaches our log.
  WorldSpec spec;
  spec.world_file = testing::SourcePath("worlds/open_field.xml");
  spec.vehicle_template = testing::SourcePath("worlds/quadrotor.xml");
  ASSERT_TRUE(World::Create(spec).ok());
  std::string logged;
  const LogSink previous = SetLogSink([&](LogLevel level, const std::string& message) {
    if (level == LogLevel::kWarning) logged = message;
  });
  const int before = MujocoWarningCount();
  mju_warning("test warning");
  SetLogSink(previous);
  EXPECT_EQ(MujocoWarningCount(), before + 1);
  EXPECT_NE(logged.find("test warning"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::sim
