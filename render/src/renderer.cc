// Renderer: the sim::World front end of SceneRenderer. Resolves
// "<vehicle>/<camera>" to a MuJoCo camera and its mount, and passes the
// world's visibility flags down.
#include "uavtb/render/renderer.h"

#include <mujoco/mujoco.h>

#include <vector>

#include "uavtb/render/scene_renderer.h"

namespace uavtb::render {
namespace {

struct ResolvedCamera {
  const sim::CameraMount* mount = nullptr;
  internal::CameraView view;
};

StatusOr<ResolvedCamera> Resolve(const sim::World& world, const std::string& camera) {
  const size_t slash = camera.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == camera.size()) {
    return Status::Error("render: camera '" + camera + "' is not '<vehicle>/<camera>'");
  }
  const std::string vehicle = camera.substr(0, slash);
  const std::string name = camera.substr(slash + 1);
  // "world/<name>": a camera fixed in the world (sim::WorldSpec::world_cameras).
  const bool fixed = vehicle == sim::kWorldCameraOwner;
  const int v = fixed ? -1 : world.VehicleIndex(vehicle);
  if (!fixed && v < 0) {
    return Status::Error("render: camera '" + camera + "': no vehicle '" + vehicle + "'");
  }

  ResolvedCamera resolved;
  for (const sim::CameraMount& mount :
       fixed ? world.world_cameras() : world.vehicle_spec(v).cameras) {
    if (mount.name == name) resolved.mount = &mount;
  }
  resolved.view.cam_id = world.CameraId(vehicle, name);
  if (resolved.mount == nullptr || resolved.view.cam_id < 0) {
    return Status::Error("render: vehicle '" + vehicle + "' has no camera '" + name + "'");
  }
  resolved.view.width = resolved.mount->width;
  resolved.view.height = resolved.mount->height;
  for (const sim::ObjectInfo& object : world.objects()) {
    if (object.kind == "vehicle" && object.name == vehicle) {
      resolved.view.carrier_label_id = object.label_id;
    }
  }
  return resolved;
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<internal::SceneRenderer> scene;
  std::vector<bool> visible;  // per object, refreshed every frame
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

StatusOr<std::unique_ptr<Renderer>> Renderer::Create(const sim::World& world) {
  StatusOr<std::unique_ptr<internal::SceneRenderer>> scene =
      internal::SceneRenderer::Create(world.model(), world.objects());
  if (!scene.ok()) return scene.status();
  std::unique_ptr<Renderer> renderer(new Renderer());
  renderer->impl_->scene = std::move(scene).value();
  renderer->impl_->visible.resize(world.objects().size());
  return renderer;
}

StatusOr<Frame> Renderer::Render(const sim::World& world, const std::string& camera,
                                 const RenderRequest& request, GroundTruth* truth) {
  internal::SceneRenderer& scene = *impl_->scene;
  if (world.model() != scene.model()) {
    return Status::Error("render: renderer was created for another world's model");
  }
  StatusOr<ResolvedCamera> resolved = Resolve(world, camera);
  if (!resolved.ok()) return resolved.status();

  const std::vector<sim::ObjectInfo>& objects = scene.objects();
  for (size_t i = 0; i < objects.size(); ++i)
    impl_->visible[i] = world.visible(objects[i].label_id);

  Frame frame;
  frame.stamp = world.time();
  frame.camera = camera;
  const internal::CameraView& view = resolved->view;
  frame.camera_model =
      scene.Intrinsics(view.cam_id, view.width, view.height)
          .SetMount(resolved->mount->pos_body, MountRotation(resolved->mount->rpy_deg));
  Status status =
      scene.Render(world.data(), view, impl_->visible, request, &frame.image, truth, &timings_);
  if (!status.ok()) return status;
  return frame;
}

StatusOr<CameraModel> Renderer::Model(const sim::World& world, const std::string& camera) const {
  StatusOr<ResolvedCamera> resolved = Resolve(world, camera);
  if (!resolved.ok()) return resolved.status();
  const internal::CameraView& view = resolved->view;
  CameraModel model = impl_->scene->Intrinsics(view.cam_id, view.width, view.height);
  model.SetMount(resolved->mount->pos_body, MountRotation(resolved->mount->rpy_deg));
  return model;
}

}  // namespace uavtb::render
