// The MuJoCo rendering layer under Renderer (private to render/): works on a
// raw (const mjModel*, mjData*) pair, a camera id and an object table, so it
// is testable with tiny MJCF models and no sim::World.
//
// Per frame:
//  - one mjv_updateScene; hidden objects are removed from the scene (so they
//    vanish from colour, depth and segmentation alike), and so are geoms
//    outside the view frustum (MuJoCo draws every geom it is given, and
//    llvmpipe pays for each);
//  - one colour pass, depth read back with it; or, for an infrared request,
//    one infrared pass instead (every geom redrawn emissive and unlit at its
//    temperature's encoded grey, thermal.h), depth read back with it;
//  - one segmentation pass on the same scene with the segmentation flags set,
//    in a single-sample context; for labels alone it draws only the geoms
//    that can reach the labelled objects' image rectangle and reads back that
//    rectangle only;
//  - for unoccluded counts, one segmentation pass per candidate object with
//    every other geom removed, reading back the object's rectangle.
// Read-back buffers are allocated once, at the off-screen size.
#pragma once

#include <mujoco/mujoco.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/frame.h"
#include "uavtb/render/pixel_convert.h"
#include "uavtb/render/renderer.h"
#include "uavtb/render/thermal.h"
#include "uavtb/render/view_frustum.h"
#include "uavtb/sim/world.h"

namespace uavtb::render::internal {

// Wall time of a stage, for RenderTimings.
class Stopwatch {
 public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Which camera of the model to render, at which size, and which object
// carries it (that object gets no label; 0: none).
struct CameraView {
  int cam_id = -1;
  int width = 0;
  int height = 0;
  int carrier_label_id = 0;
};

// Relative pose and angles of an object seen from a camera (ObjectLabel's
// geometric fields). R_world_cam is the OpenCV camera frame.
ObjectLabel PoseLabel(const Vec3& p_world_cam, const Mat3& R_world_cam, const Vec3& p_world_obj,
                      const Quat& q_world_obj);

// R_world_cam (OpenCV) of MuJoCo camera cam_id: MuJoCo cameras look along
// their -z with +y up, so R_world_cvcam = R_world_mjcam * diag(1, -1, -1).
Mat3 CameraRotationInWorld(const mjData* d, int cam_id);

class SceneRenderer {
 public:
  // objects: label table; geom ids index m's geoms, label ids are >= 1.
  // Uses the process's GL context; m must outlive the renderer.
  static StatusOr<std::unique_ptr<SceneRenderer>> Create(const mjModel* m,
                                                         std::vector<sim::ObjectInfo> objects);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders `view` of state d (kinematics must be current: after mj_step or
  // mj_forward). visible[i] == false hides objects_[i]; visible must have one
  // entry per object. Always writes image (CV_8UC3 BGR, or CV_8UC1 for an
  // infrared request); writes depth, segmentation and labels into truth as
  // `request` asks (nothing when truth is null).
  Status Render(mjData* d, const CameraView& view, const std::vector<bool>& visible,
                const RenderRequest& request, cv::Mat* image, GroundTruth* truth,
                RenderTimings* timings);

  // Intrinsics of a camera rendered at width x height (MuJoCo's cam_fovy).
  CameraModel Intrinsics(int cam_id, int width, int height) const;

  const mjModel* model() const { return m_; }
  const std::vector<sim::ObjectInfo>& objects() const { return objects_; }
  int offscreen_width() const { return con_.offWidth; }
  int offscreen_height() const { return con_.offHeight; }

 private:
  SceneRenderer(const mjModel* m, std::vector<sim::ObjectInfo> objects);

  Status CheckView(const CameraView& view) const;
  // mjv_updateScene, then removes hidden objects' geoms and geoms outside the
  // frustum, and renumbers segids. Infrared frames have no shadows or
  // reflections, so geoms outside the frustum never matter to them.
  void UpdateScene(mjData* d, const CameraView& view, const std::vector<bool>& visible,
                   bool infrared);
  // Whether geoms outside the frustum can change the picture: shadows cast
  // into view, or reflections in a mirror-like geom.
  bool OffscreenGeomsMatter() const;
  // Draws the scene into the off-screen buffer (colour or segmentation pass).
  void Draw(const CameraView& view, bool segmentation, RenderTimings* timings);
  // Reads back a rectangle (OpenGL convention: rows from the bottom) of the
  // last colour or segmentation draw.
  void Read(const mjrRect& rect, bool segmentation, unsigned char* rgb, float* depth,
            RenderTimings* timings);
  // The GL resources a pass draws with (see segmentation_con_).
  mjrContext* Context(bool segmentation) {
    return segmentation && has_segmentation_con_ ? &segmentation_con_ : &con_;
  }
  void RenderColor(const CameraView& view, cv::Mat* bgr, cv::Mat* depth_m, RenderTimings* timings);
  // The infrared pass (thermal.h): recolours this frame's scene geoms, draws
  // without lights, shadows, reflections, fog or skybox, and turns the
  // read-back into counts and the AGC's 8-bit image.
  void RenderInfrared(const CameraView& view, const IrOptions& options, cv::Mat* image,
                      cv::Mat* depth_m, RenderTimings* timings);
  // Depth read-back of the last full-frame pass to metres.
  void ConvertDepth(const CameraView& view, cv::Mat* depth_m, RenderTimings* timings);
  // Fills stats_ and, when object_id is given, the whole image's labels (and
  // depth_m, when given, from the same pass). Without object_id only the
  // image rectangle labelled objects can cover is drawn (geoms that cannot
  // reach it left out) and read back. Needs the scene saved (SaveScene).
  void RenderSegmentation(const CameraView& view, cv::Mat* object_id, cv::Mat* depth_m,
                          RenderTimings* timings);
  // Pixels object `index` covers with every other geom removed from the
  // scene; needs the scene saved (labels.cc).
  int CountUnoccluded(const CameraView& view, int index, RenderTimings* timings);
  // The frame's scene is kept in scene_geoms_ while passes draw subsets.
  void SaveScene();
  void RestoreScene();
  // Image rectangle a saved scene geom can cover (the whole image for planes,
  // height fields and non-model geoms, whose bounds are not known here).
  cv::Rect GeomBounds(const mjvGeom& geom, const CameraView& view) const;
  // Fills truth->labels from the decoded segmentation statistics (labels.cc).
  void MakeLabels(const mjData* d, const CameraView& view, const std::vector<bool>& visible,
                  bool with_unoccluded, GroundTruth* truth, RenderTimings* timings);

  const mjModel* m_;
  std::vector<sim::ObjectInfo> objects_;
  int max_label_id_ = 0;
  std::vector<int> object_of_geom_;            // per model geom: index in objects_, -1 if none
  std::vector<int> object_of_scene_geom_;      // per scene geom of this frame, likewise
  std::vector<std::uint16_t> label_of_color_;  // segid + 1 -> label id, this frame
  std::vector<PixelStats> stats_;              // per label id, this frame
  ThermalTable thermal_;                       // apparent temperatures, per model geom

  mjvScene scn_;
  mjvOption opt_;
  mjvCamera cam_;
  mjrContext con_;
  // Segmentation passes draw into a second context without multisampling
  // when the model asks for MSAA: a multisample buffer only costs them time
  // (4x clear, resolve on read-back) and a resolve could blend id colours.
  mjrContext segmentation_con_;
  bool has_segmentation_con_ = false;
  std::optional<ViewFrustum> frustum_;  // this frame's
  std::vector<mjvGeom> scene_geoms_;    // the frame's scene, kept while passes draw subsets
  int scene_ngeom_ = 0;

  std::vector<unsigned char> rgb_;  // colour read-back, off-screen size
  std::vector<float> depth_;        // depth read-back, off-screen size
  std::vector<unsigned char> seg_;  // segmentation read-back, off-screen size
  cv::Mat ir_counts_;               // infrared frame in 14-bit counts (CV_16UC1)
};

}  // namespace uavtb::render::internal
