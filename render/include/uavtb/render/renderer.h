// Renderer: the only user of mjv_/mjr_ (ARCHITECTURE.md). One OSMesa context
// per process, an off-screen buffer sized to the largest camera (the MJCF's
// <visual><global offwidth offheight>).
#pragma once

#include <memory>
#include <string>

#include "uavtb/core/status.h"
#include "uavtb/render/frame.h"
#include "uavtb/sim/world.h"

namespace uavtb::render {

struct RenderRequest {
  bool depth = false;         // linearised depth in metres
  bool segmentation = false;  // object id per pixel
  bool labels = true;         // ground-truth labels (needs a segmentation render)
  bool visibility = true;     // unoccluded pixel counts (one extra render per object in view)
};

struct RenderTimings {  // milliseconds of the last Render call
  double scene_ms = 0, rgb_ms = 0, depth_ms = 0, segmentation_ms = 0, labels_ms = 0;
};

class Renderer {
 public:
  // Creates the process's OSMesa context (fails if one exists already).
  static StatusOr<std::unique_ptr<Renderer>> Create(const sim::World& world);
  ~Renderer();

  // Renders camera `camera` ("<vehicle>/<camera>") of the world's current state.
  // The Frame's stamp is world.time().
  StatusOr<Frame> Render(const sim::World& world, const std::string& camera,
                         const RenderRequest& request, GroundTruth* truth);

  // Camera model (intrinsics + mount) of a camera, as the renderer uses it.
  StatusOr<CameraModel> Model(const sim::World& world, const std::string& camera) const;

  const RenderTimings& last_timings() const { return timings_; }

 private:
  Renderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderTimings timings_;
};

}  // namespace uavtb::render
