// The environment overrides reach the rendered image: the renderer's context
// is made from the model after they are applied (textures included).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "uavtb/render/renderer.h"

namespace uavtb::render {
namespace {

// Mean BGR of the lower half (the ground) and of the top rows (the sky) of
// the follower's level nose camera over open_field.xml.
struct Look {
  cv::Scalar ground, sky;
};

Look Render(const sim::EnvironmentOptions& environment) {
  sim::WorldSpec spec;
  spec.world_file = std::string(UAVTB_SOURCE_DIR) + "/worlds/open_field.xml";
  spec.vehicle_template = std::string(UAVTB_SOURCE_DIR) + "/worlds/quadrotor.xml";
  spec.environment = environment;
  sim::VehicleSpec follower;
  follower.name = "follower";
  follower.start_pos = Vec3(0, 0, 30);
  sim::CameraMount nose;
  nose.name = "nose";
  nose.width = 160;
  nose.height = 120;
  follower.cameras = {nose};
  spec.vehicles = {follower};
  StatusOr<std::unique_ptr<sim::World>> world = sim::World::Create(spec);
  EXPECT_TRUE(world.ok()) << world.status().message();
  if (!world.ok()) return {};
  StatusOr<std::unique_ptr<Renderer>> renderer = Renderer::Create(*world.value());
  EXPECT_TRUE(renderer.ok()) << renderer.status().message();
  if (!renderer.ok()) return {};
  GroundTruth truth;
  StatusOr<Frame> frame =
      renderer.value()->Render(*world.value(), "follower/nose", RenderRequest{}, &truth);
  EXPECT_TRUE(frame.ok()) << frame.status().message();
  if (!frame.ok()) return {};
  const cv::Mat& image = frame->image;
  return {cv::mean(image.rowRange(image.rows / 2 + 10, image.rows)),
          cv::mean(image.rowRange(0, 20))};
}

TEST(EnvironmentRenderTest, ALowSunDarkensAndReddensTheGroundAndTheSky) {
  const Look file = Render({});
  sim::EnvironmentOptions evening;
  evening.time_of_day_h = 17.3;  // about 8 deg high in the west
  const Look low = Render(evening);
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(low.ground[c], 0.8 * file.ground[c]) << c;
    EXPECT_LT(low.sky[c], file.sky[c]) << c;
  }
  // BGR: red against blue, ground lit by an orange sun.
  EXPECT_GT(low.ground[2] / low.ground[0], file.ground[2] / file.ground[0]);
}

TEST(EnvironmentRenderTest, GravelGroundIsGreyWhereGrassIsGreen) {
  const Look grass = Render({});
  sim::EnvironmentOptions o;
  o.ground = "gravel";
  const Look gravel = Render(o);
  const double grass_green = grass.ground[1] - grass.ground[2];
  const double gravel_green = gravel.ground[1] - gravel.ground[2];
  EXPECT_GT(grass_green, 10);
  EXPECT_LT(gravel_green, 0.5 * grass_green);
}

}  // namespace
}  // namespace uavtb::render
