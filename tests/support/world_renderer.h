// A real sim::World with its render::Renderer for render tests and benches:
// the open field with quadrotors from the shipped templates, built once per
// test suite (building takes seconds), and a fixture that fails a test on any
// MuJoCo warning.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/render/renderer.h"
#include "uavtb/sim/world.h"

namespace uavtb::testing {

// worlds/open_field.xml and worlds/quadrotor.xml of the source tree.
sim::WorldSpec OpenFieldSpec();

// A vehicle of the quadrotor template at `p` carrying `cameras`.
sim::VehicleSpec Quadrotor(const std::string& name, const Vec3& p,
                           std::vector<sim::CameraMount> cameras = {});

// A camera mount of the given name and size (the template's other defaults).
sim::CameraMount Camera(const std::string& name, int width, int height);

struct WorldRenderer {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<render::Renderer> renderer;
};
StatusOr<WorldRenderer> CreateWorldRenderer(const sim::WorldSpec& spec);

// One World and Renderer shared by the tests of a suite: `Derived` defines
// `static sim::WorldSpec Spec()`. Tests see them as world_ and renderer_.
template <class Derived>
class WorldRendererSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    StatusOr<WorldRenderer> built = CreateWorldRenderer(Derived::Spec());
    ASSERT_TRUE(built.ok()) << built.status().message();
    shared_ = new WorldRenderer(std::move(built).value());
    world_ = shared_->world.get();
    renderer_ = shared_->renderer.get();
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
    world_ = nullptr;
    renderer_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(renderer_, nullptr);
    warnings_before_ = sim::MujocoWarningCount();
  }
  void TearDown() override {
    EXPECT_EQ(sim::MujocoWarningCount(), warnings_before_) << "MuJoCo warned (see the log)";
  }

  static inline sim::World* world_ = nullptr;
  static inline render::Renderer* renderer_ = nullptr;

 private:
  static inline WorldRenderer* shared_ = nullptr;
  int warnings_before_ = 0;
};

}  // namespace uavtb::testing
