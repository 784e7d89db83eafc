// Renderer: the only user of mjv_/mjr_ (ARCHITECTURE.md). One OSMesa context
// per process, an off-screen buffer sized to the largest camera (the MJCF's
// <visual><global offwidth offheight>).
//
// Per frame: one scene update (hidden objects and geoms outside the view
// frustum removed), one colour pass (depth read back with it), one
// segmentation pass when segmentation or labels are asked for, and one more
// segmentation pass per object that may be in view when visibility is asked
// for (drawing that object alone, reading back only its image rectangle).
// RenderTimings says where the time went. Quality and cost are the world
// MJCF's: <quality offsamples> (MSAA), the ground plane's grid spacing
// (size[2]: MuJoCo draws up to 200 x 200 lit quads), shadows, reflections.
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
  bool visibility = true;     // unoccluded pixel counts (one extra render per object in view);
                              // off: unoccluded_px and visible_fraction stay 0
};

struct RenderTimings {         // milliseconds of the last Render call
  double scene_ms = 0;         // mjv_updateScene, removing hidden and culled geoms
  double rgb_ms = 0;           // colour pass: draw, read-back (depth with it), flip + BGR
  double depth_ms = 0;         // depth linearisation + flip
  double segmentation_ms = 0;  // segmentation pass: draw, read-back, decode
  double labels_ms = 0;        // poses, boxes and the unoccluded passes
  // Totals over every pass above, to see where the time goes.
  double gl_draw_ms = 0;      // mjr_render + glFinish (llvmpipe rasterises here)
  double gl_read_ms = 0;      // mjr_readPixels (multisample resolve + copy to memory)
  int draw_calls = 0;         // mjr_render calls, every pass
  int unoccluded_passes = 0;  // extra segmentation renders for ObjectLabel::unoccluded_px
  int drawn_geoms = 0;        // geoms in the scene after hiding and frustum culling
};

class Renderer {
 public:
  // Uploads the world's model to the process's OSMesa context (created on
  // first use and shared by every Renderer). Fails if OSMesa is unavailable.
  // The renderer is bound to this world's model; the world must outlive it.
  static StatusOr<std::unique_ptr<Renderer>> Create(const sim::World& world);
  ~Renderer();

  // Renders camera `camera` ("<vehicle>/<camera>") of the world's current state.
  // The Frame's stamp is world.time(). Objects with world.visible() false
  // vanish from the image, depth and segmentation. With truth == nullptr only
  // the image is rendered. Fails (nothing rendered) for an unknown camera, a
  // camera larger than the off-screen buffer, or another world's model.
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
