// Shared pieces of the sim tests: a fixture that fails on any MuJoCo warning,
// scratch files for tiny worlds, and a closed-loop flight recorder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "uavtb/sim/autopilot.h"
#include "uavtb/sim/world.h"

namespace uavtb::sim::testing {

inline std::filesystem::path SourcePath(const std::string& relative) {
  return std::filesystem::path(UAVTB_SOURCE_DIR) / relative;
}

// A flat ground and nothing else: cheap to step, enough for flight tests.
inline constexpr char kFlatWorld[] = R"(<mujoco model="flat">
  <option timestep="0.002" gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="ground" type="plane" size="200 200 1"/>
  </worldbody>
</mujoco>
)";

// The same without gravity: free-body kinematics and drag in isolation.
inline constexpr char kZeroGravityWorld[] = R"(<mujoco model="space">
  <option timestep="0.002" gravity="0 0 0"/>
  <worldbody/>
</mujoco>
)";

class SimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    warnings_at_start_ = MujocoWarningCount();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("uavtb_sim_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    EXPECT_EQ(MujocoWarningCount(), warnings_at_start_) << "MuJoCo warned (see the log)";
  }

  std::filesystem::path WriteFile(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  // One quadrotor "uav" at (0, 0, 30) in the given world text.
  WorldSpec SpecWith(const std::string& world_text) const {
    WorldSpec spec;
    spec.world_file = WriteFile("world.xml", world_text);
    spec.vehicle_template = SourcePath("worlds/quadrotor.xml");
    VehicleSpec uav;
    uav.name = "uav";
    spec.vehicles.push_back(uav);
    return spec;
  }

  std::unique_ptr<World> MakeWorld(const WorldSpec& spec) const {
    StatusOr<std::unique_ptr<World>> world = World::Create(spec);
    EXPECT_TRUE(world.ok()) << world.status().message();
    return world.ok() ? std::move(world).value() : nullptr;
  }

  int warnings_at_start_ = 0;
  std::filesystem::path dir_;
};

// What a closed-loop flight recorded, one sample per physics step.
struct FlightLog {
  std::vector<double> t_s;
  std::vector<VehicleState> state;
};

// Flies vehicle 0 under `autopilot` for `duration_s`, running the autopilot
// every physics step. `before_step(t_s)` may change setpoints on the way.
inline FlightLog Fly(World& world, Autopilot& autopilot, double duration_s,
                     const std::function<void(double)>& before_step = nullptr) {
  FlightLog log;
  const double dt = ToSeconds(world.timestep());
  const double t0 = ToSeconds(world.time());
  while (ToSeconds(world.time()) - t0 < duration_s - 1e-9) {
    if (before_step) before_step(ToSeconds(world.time()) - t0);
    world.SetMotorCommands(0, autopilot.Update(world.TrueState(0), dt));
    world.Step();
    log.t_s.push_back(ToSeconds(world.time()) - t0);
    log.state.push_back(world.TrueState(0));
  }
  return log;
}

// Last time at which |signal - target| exceeded band (0 if never).
inline double SettlingTime(const std::vector<double>& t_s, const std::vector<double>& signal,
                           double target, double band) {
  double settled_at = 0.0;
  for (size_t i = 0; i < t_s.size(); ++i) {
    if (std::abs(signal[i] - target) > band) settled_at = t_s[i];
  }
  return settled_at;
}

}  // namespace uavtb::sim::testing
