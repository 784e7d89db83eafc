// SceneRenderer: ground-truth labels per frame (ObjectLabel, frame.h).
#include <algorithm>
#include <cmath>

#include "uavtb/render/scene_renderer.h"

namespace uavtb::render::internal {

ObjectLabel PoseLabel(const Vec3& p_world_cam, const Mat3& R_world_cam, const Vec3& p_world_obj,
                      const Quat& q_world_obj) {
  ObjectLabel label;
  label.p_cam_obj = R_world_cam.transpose() * (p_world_obj - p_world_cam);
  label.q_cam_obj = Quat(R_world_cam.transpose() * q_world_obj.toRotationMatrix()).normalized();
  const Vec3& p = label.p_cam_obj;
  label.range_m = p.norm();
  label.azimuth_rad = std::atan2(p.x(), p.z());
  label.elevation_rad = std::atan2(-p.y(), std::hypot(p.x(), p.z()));
  return label;
}

int SceneRenderer::CountUnoccluded(const CameraView& view, int index, RenderTimings* timings) {
  // The object's geoms alone, and the image rectangle their bounding spheres
  // can cover: only that much is read back.
  int n = 0;
  cv::Rect bounds;
  for (int i = 0; i < scene_ngeom_; ++i) {
    if (object_of_scene_geom_[i] != index) continue;
    scn_.geoms[n++] = scene_geoms_[i];
    bounds |= GeomBounds(scene_geoms_[i], view);
  }
  scn_.ngeom = n;
  if (n == 0 || bounds.empty()) return 0;
  Draw(view, /*segmentation=*/true, timings);
  // OpenGL rows count from the bottom.
  const mjrRect rect{bounds.x, view.height - bounds.y - bounds.height, bounds.width, bounds.height};
  Read(rect, /*segmentation=*/true, seg_.data(), nullptr, timings);
  ++timings->unoccluded_passes;
  return CountCoveredPixels(seg_.data(), bounds.width, bounds.height);
}

void SceneRenderer::MakeLabels(const mjData* d, const CameraView& view,
                               const std::vector<bool>& visible, bool with_unoccluded,
                               GroundTruth* truth, RenderTimings* timings) {
  Stopwatch labels_time;
  const CameraModel camera = Intrinsics(view.cam_id, view.width, view.height);
  const Vec3 p_world_cam(d->cam_xpos[3 * view.cam_id], d->cam_xpos[3 * view.cam_id + 1],
                         d->cam_xpos[3 * view.cam_id + 2]);
  const Mat3 R_world_cam = CameraRotationInWorld(d, view.cam_id);

  truth->labels.reserve(objects_.size());
  for (size_t i = 0; i < objects_.size(); ++i) {
    const sim::ObjectInfo& object = objects_[i];
    if (object.label_id == view.carrier_label_id) continue;
    const mjtNum* xpos = d->xpos + 3 * object.body_id;
    const mjtNum* xquat = d->xquat + 4 * object.body_id;
    ObjectLabel label = PoseLabel(p_world_cam, R_world_cam, Vec3(xpos[0], xpos[1], xpos[2]),
                                  Quat(xquat[0], xquat[1], xquat[2], xquat[3]));
    label.label_id = object.label_id;
    label.name = object.name;

    const PixelStats& stats = stats_[object.label_id];
    label.visible_px = stats.count;
    label.in_view = stats.count > 0;
    if (label.in_view) {
      label.box = cv::Rect(stats.u_min, stats.v_min, stats.u_max - stats.u_min + 1,
                           stats.v_max - stats.v_min + 1);
    }

    // One extra render per candidate: objects with a visible pixel, or whose
    // origin projects into the image (in front of the camera, perhaps fully
    // occluded). The others have no visible pixel, so their visible fraction
    // is 0 whatever they would cover; skipping them keeps the passes to the
    // objects that matter, at the price of unoccluded_px = 0 for a fully
    // occluded object whose origin is outside the image. Hidden objects are
    // not rendered at all and count 0.
    const std::optional<Vec2> uv_origin = camera.Project(label.p_cam_obj);
    const bool candidate = with_unoccluded && visible[i] &&
                           (label.in_view || (uv_origin && camera.InImage(*uv_origin)));
    if (candidate) {
      label.unoccluded_px = CountUnoccluded(view, static_cast<int>(i), timings);
      // The object alone covers at least what it shows among the others;
      // clamp against rasterisation ties at shared edges.
      label.unoccluded_px = std::max(label.unoccluded_px, label.visible_px);
      if (label.unoccluded_px > 0) {
        label.visible_fraction = static_cast<double>(label.visible_px) / label.unoccluded_px;
      }
    }
    truth->labels.push_back(std::move(label));
  }
  timings->labels_ms = labels_time.ms();
}

}  // namespace uavtb::render::internal
