#include "support/world_renderer.h"

namespace uavtb::testing {

sim::WorldSpec OpenFieldSpec() {
  sim::WorldSpec spec;
  spec.world_file = std::string(UAVTB_SOURCE_DIR) + "/worlds/open_field.xml";
  spec.vehicle_template = std::string(UAVTB_SOURCE_DIR) + "/worlds/quadrotor.xml";
  return spec;
}

sim::VehicleSpec Quadrotor(const std::string& name, const Vec3& p,
                           std::vector<sim::CameraMount> cameras) {
  sim::VehicleSpec v;
  v.name = name;
  v.start_pos = p;
  v.cameras = std::move(cameras);
  return v;
}

sim::CameraMount Camera(const std::string& name, int width, int height) {
  sim::CameraMount m;
  m.name = name;
  m.width = width;
  m.height = height;
  return m;
}

StatusOr<WorldRenderer> CreateWorldRenderer(const sim::WorldSpec& spec) {
  WorldRenderer out;
  StatusOr<std::unique_ptr<sim::World>> world = sim::World::Create(spec);
  if (!world.ok()) return Status::Error("World::Create: " + world.status().message());
  out.world = std::move(world).value();
  StatusOr<std::unique_ptr<render::Renderer>> renderer = render::Renderer::Create(*out.world);
  if (!renderer.ok()) return Status::Error("Renderer::Create: " + renderer.status().message());
  out.renderer = std::move(renderer).value();
  return out;
}

}  // namespace uavtb::testing
