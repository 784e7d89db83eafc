// SceneRenderer: scene update and the colour / segmentation passes.
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <string>

#include "gl_context.h"
#include "uavtb/render/scene_renderer.h"

namespace uavtb::render::internal {
namespace {

// Room for geoms beyond the model's own (tendons, skins); decor (sites,
// frames, lights) is not drawn, see UpdateScene.
constexpr int kExtraSceneGeoms = 256;

mjrRect Viewport(const CameraView& view) { return mjrRect{0, 0, view.width, view.height}; }

}  // namespace

Mat3 CameraRotationInWorld(const mjData* d, int cam_id) {
  // cam_xmat is row-major R_world_mjcam.
  const Mat3 R_world_mjcam =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * cam_id);
  return R_world_mjcam * Vec3(1, -1, -1).asDiagonal();
}

SceneRenderer::SceneRenderer(const mjModel* m, std::vector<sim::ObjectInfo> objects)
    : m_(m), objects_(std::move(objects)) {
  mjv_defaultScene(&scn_);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
  mjr_defaultContext(&con_);
  mjr_defaultContext(&segmentation_con_);
}

StatusOr<std::unique_ptr<SceneRenderer>> SceneRenderer::Create(
    const mjModel* m, std::vector<sim::ObjectInfo> objects) {
  if (m == nullptr) return Status::Error("render: no model");
  for (const sim::ObjectInfo& obj : objects) {
    if (obj.label_id < 1 || obj.label_id > 0xFFFF) {
      return Status::Error("render: object '" + obj.name + "' has label id " +
                           std::to_string(obj.label_id) + " outside [1, 65535]");
    }
    if (obj.body_id < 0 || obj.body_id >= m->nbody) {
      return Status::Error("render: object '" + obj.name + "' has no valid body id");
    }
    const auto bad_geom = std::find_if(obj.geom_ids.begin(), obj.geom_ids.end(),
                                       [m](int g) { return g < 0 || g >= m->ngeom; });
    if (bad_geom != obj.geom_ids.end()) {
      return Status::Error("render: object '" + obj.name + "' lists geom id " +
                           std::to_string(*bad_geom) + " not in the model");
    }
  }
  StatusOr<ThermalTable> thermal = ThermalTable::FromModel(m);
  if (!thermal.ok()) return thermal.status();
  if (Status gl = MakeGlContextCurrent(); !gl.ok()) return gl;

  std::unique_ptr<SceneRenderer> r(new SceneRenderer(m, std::move(objects)));
  r->thermal_ = std::move(thermal).value();
  // Uploads meshes, textures and builtin shapes and creates the off-screen
  // framebuffer (offwidth x offheight, offsamples MSAA) in the current context.
  mjr_makeContext(m, &r->con_, mjFONTSCALE_100);
  if (r->con_.offFBO == 0) {
    return Status::Error("render: MuJoCo could not create its off-screen framebuffer");
  }
  if (m->vis.quality.offsamples > 0) {
    // mjr_makeContext reads the model only during the call and takes the
    // sample count from it: a shallow copy with offsamples = 0 shares every
    // array and changes nothing else.
    mjModel single_sample = *m;
    single_sample.vis.quality.offsamples = 0;
    mjr_makeContext(&single_sample, &r->segmentation_con_, mjFONTSCALE_50);
    if (r->segmentation_con_.offFBO == 0) {
      return Status::Error("render: MuJoCo could not create the segmentation framebuffer");
    }
    r->has_segmentation_con_ = true;
  }
  mjv_makeScene(m, &r->scn_, m->ngeom + kExtraSceneGeoms);

  r->object_of_geom_.assign(m->ngeom, -1);
  for (size_t i = 0; i < r->objects_.size(); ++i) {
    for (int g : r->objects_[i].geom_ids) r->object_of_geom_[g] = static_cast<int>(i);
    r->max_label_id_ = std::max(r->max_label_id_, r->objects_[i].label_id);
  }
  const int maxgeom = r->scn_.maxgeom;
  r->object_of_scene_geom_.resize(maxgeom);
  r->label_of_color_.reserve(maxgeom + 1);
  r->scene_geoms_.resize(maxgeom);
  r->stats_.resize(r->max_label_id_ + 1);
  const size_t pixels = static_cast<size_t>(r->con_.offWidth) * r->con_.offHeight;
  r->rgb_.resize(3 * pixels);
  r->seg_.resize(3 * pixels);
  r->depth_.resize(pixels);
  return r;
}

SceneRenderer::~SceneRenderer() {
  // GL objects can only be freed with their context current.
  if (MakeGlContextCurrent().ok()) {
    mjr_freeContext(&con_);
    if (has_segmentation_con_) mjr_freeContext(&segmentation_con_);
  }
  mjv_freeScene(&scn_);
}

CameraModel SceneRenderer::Intrinsics(int cam_id, int width, int height) const {
  return CameraModel::FromFovy(m_->cam_fovy[cam_id], width, height);
}

Status SceneRenderer::CheckView(const CameraView& view) const {
  if (view.cam_id < 0 || view.cam_id >= m_->ncam) {
    return Status::Error("render: camera id " + std::to_string(view.cam_id) + " not in the model");
  }
  if (view.width <= 0 || view.height <= 0 || view.width > con_.offWidth ||
      view.height > con_.offHeight) {
    const char* name = mj_id2name(m_, mjOBJ_CAMERA, view.cam_id);
    return Status::Error("render: camera '" + std::string(name ? name : "?") + "' is " +
                         std::to_string(view.width) + "x" + std::to_string(view.height) +
                         " but the off-screen buffer is " + std::to_string(con_.offWidth) + "x" +
                         std::to_string(con_.offHeight) +
                         "; raise <visual><global offwidth offheight> in the world MJCF");
  }
  return Status::Ok();
}

Status SceneRenderer::Render(mjData* d, const CameraView& view, const std::vector<bool>& visible,
                             const RenderRequest& request, cv::Mat* image, GroundTruth* truth,
                             RenderTimings* timings) {
  *timings = RenderTimings{};
  if (Status s = CheckView(view); !s.ok()) return s;
  if (visible.size() != objects_.size()) {
    return Status::Error("render: visibility flags for " + std::to_string(visible.size()) +
                         " objects, the table has " + std::to_string(objects_.size()));
  }
  if (request.ir) {
    if (Status s = request.ir->Validate(); !s.ok()) return Status::Error("render: " + s.message());
  }
  if (Status gl = MakeGlContextCurrent(); !gl.ok()) return gl;

  const bool want_depth = truth != nullptr && request.depth;
  const bool want_labels = truth != nullptr && request.labels;
  const bool want_segmentation = truth != nullptr && request.segmentation;

  Stopwatch scene_time;
  UpdateScene(d, view, visible, request.ir.has_value());
  timings->scene_ms = scene_time.ms();
  timings->drawn_geoms = scn_.ngeom;

  // With a segmentation the depth is read from its single-sample pass, so
  // that depth and object ids agree on every pixel (the image pass's
  // multisample resolve keeps one sample per pixel, not the pixel centre:
  // at object edges it can hold the background's depth).
  cv::Mat* depth_m = want_depth ? &truth->depth_m : nullptr;
  cv::Mat* image_pass_depth = want_segmentation ? nullptr : depth_m;
  if (request.ir) {
    RenderInfrared(view, *request.ir, image, image_pass_depth, timings);
  } else {
    RenderColor(view, image, image_pass_depth, timings);
  }
  if (truth == nullptr) return Status::Ok();
  if (!want_depth) truth->depth_m.release();
  truth->labels.clear();
  if (!want_segmentation) truth->object_id.release();
  if (want_segmentation || want_labels) {
    SaveScene();
    RenderSegmentation(view, want_segmentation ? &truth->object_id : nullptr,
                       want_segmentation ? depth_m : nullptr, timings);
    if (want_labels) MakeLabels(d, view, visible, request.visibility, truth, timings);
    RestoreScene();
  }
  return Status::Ok();
}

void SceneRenderer::UpdateScene(mjData* d, const CameraView& view, const std::vector<bool>& visible,
                                bool infrared) {
  cam_.type = mjCAMERA_FIXED;
  cam_.fixedcamid = view.cam_id;
  // Static and dynamic geoms only: a camera should not see decor (sites,
  // joint axes, contact points), which mjCAT_ALL would add.
  mjv_updateScene(m_, d, &opt_, nullptr, &cam_, mjCAT_STATIC | mjCAT_DYNAMIC, &scn_);

  const double extent = m_->stat.extent;
  const Vec3 p_world_cam(d->cam_xpos[3 * view.cam_id], d->cam_xpos[3 * view.cam_id + 1],
                         d->cam_xpos[3 * view.cam_id + 2]);
  frustum_.emplace(Intrinsics(view.cam_id, view.width, view.height), p_world_cam,
                   CameraRotationInWorld(d, view.cam_id), m_->vis.map.znear * extent,
                   m_->vis.map.zfar * extent);
  const bool cull = infrared || !OffscreenGeomsMatter();

  // Remove hidden objects and geoms outside the frustum, and renumber segids
  // to the compacted indices, so a segmentation colour (segid + 1) indexes
  // label_of_color_ directly.
  label_of_color_.assign(1, 0);
  int kept = 0;
  for (int i = 0; i < scn_.ngeom; ++i) {
    const mjvGeom& geom = scn_.geoms[i];
    const bool model_geom = geom.objtype == mjOBJ_GEOM && geom.objid >= 0 && geom.objid < m_->ngeom;
    const int object = model_geom ? object_of_geom_[geom.objid] : -1;
    if (object >= 0 && !visible[object]) continue;
    // Planes and height fields are unbounded or large: always kept.
    if (cull && model_geom && geom.type != mjGEOM_PLANE && geom.type != mjGEOM_HFIELD &&
        !frustum_->MayShow(Vec3(geom.pos[0], geom.pos[1], geom.pos[2]),
                           m_->geom_rbound[geom.objid])) {
      continue;
    }
    if (kept != i) scn_.geoms[kept] = geom;
    scn_.geoms[kept].segid = kept;
    object_of_scene_geom_[kept] = object;
    label_of_color_.push_back(
        static_cast<std::uint16_t>(object >= 0 ? objects_[object].label_id : 0));
    ++kept;
  }
  scn_.ngeom = kept;
}

bool SceneRenderer::OffscreenGeomsMatter() const {
  if (scn_.flags[mjRND_SHADOW]) {
    for (int i = 0; i < scn_.nlight; ++i) {
      if (scn_.lights[i].castshadow) return true;
    }
  }
  if (scn_.flags[mjRND_REFLECTION]) {
    for (int i = 0; i < scn_.ngeom; ++i) {
      if (scn_.geoms[i].reflectance > 0) return true;
    }
  }
  return false;
}

void SceneRenderer::Draw(const CameraView& view, bool segmentation, RenderTimings* timings) {
  Stopwatch draw_time;
  mjrContext* con = Context(segmentation);
  // Binds this context's framebuffer: another pass or renderer may have
  // bound its own since.
  mjr_setBuffer(mjFB_OFFSCREEN, con);
  scn_.flags[mjRND_SEGMENT] = segmentation;
  scn_.flags[mjRND_IDCOLOR] = segmentation;
  mjr_render(Viewport(view), &scn_, con);
  // llvmpipe rasterises asynchronously; finishing here charges the drawing to
  // the draw and not to the read-back that would wait for it anyway.
  glFinish();
  scn_.flags[mjRND_SEGMENT] = 0;
  scn_.flags[mjRND_IDCOLOR] = 0;
  timings->gl_draw_ms += draw_time.ms();
  ++timings->draw_calls;
}

void SceneRenderer::Read(const mjrRect& rect, bool segmentation, unsigned char* rgb, float* depth,
                         RenderTimings* timings) {
  Stopwatch read_time;
  mjr_readPixels(rgb, depth, rect, Context(segmentation));
  timings->gl_read_ms += read_time.ms();
}

void SceneRenderer::RenderColor(const CameraView& view, cv::Mat* bgr, cv::Mat* depth_m,
                                RenderTimings* timings) {
  Stopwatch color_time;
  Draw(view, /*segmentation=*/false, timings);
  // Depth comes with the colour read: one multisample resolve for both.
  Read(Viewport(view), /*segmentation=*/false, rgb_.data(),
       depth_m != nullptr ? depth_.data() : nullptr, timings);
  RgbBottomUpToBgr(rgb_.data(), view.width, view.height, bgr);
  timings->rgb_ms = color_time.ms();
  if (depth_m != nullptr) ConvertDepth(view, depth_m, timings);
}

void SceneRenderer::RenderInfrared(const CameraView& view, const IrOptions& options, cv::Mat* image,
                                   cv::Mat* depth_m, RenderTimings* timings) {
  Stopwatch ir_time;
  // The scene is rebuilt by every frame's mjv_updateScene: recolouring it in
  // place leaves nothing to restore but the flags, which persist.
  const ThermalEncoding encoding = ThermalEncoding::For(thermal_, options);
  for (int i = 0; i < scn_.ngeom; ++i) {
    mjvGeom& geom = scn_.geoms[i];
    const std::array<float, 3> rgb =
        encoding.Rgb(thermal_.GeomK(geom.objtype == mjOBJ_GEOM ? geom.objid : -1, options));
    // Alpha stays: a transparent geom blends its temperature with what is
    // behind it (the encoding is linear) and writes no depth, as in colour.
    std::copy(rgb.begin(), rgb.end(), geom.rgba);
    // Unlit: the fixed-function colour is emission * rgba plus the lights'
    // terms, which the dark light below makes 0. Shininess stays > 0: with a
    // specular exponent of 0 the lighting evaluates pow(0, 0) where a
    // surface faces away from the light, which GLSL leaves undefined (a NaN
    // would survive the multiplication by 0 specular).
    geom.emission = 1;
    geom.specular = 0;
    geom.shininess = 0.5f;
    geom.reflectance = 0;
    geom.texid = -1;
  }
  // One light that adds nothing (the headlight and the model's lights
  // replaced): without any light mjr_render adds a global ambient of 0.3.
  mjvLight dark{};
  dark.dir[2] = -1;
  dark.directional = 1;
  scn_.lights[0] = dark;
  scn_.nlight = 1;
  std::array<mjtByte, mjNRNDFLAG> flags;
  std::copy(scn_.flags, scn_.flags + mjNRNDFLAG, flags.begin());
  for (int flag : {mjRND_SHADOW, mjRND_REFLECTION, mjRND_SKYBOX, mjRND_FOG, mjRND_HAZE}) {
    scn_.flags[flag] = 0;
  }
  Draw(view, /*segmentation=*/false, timings);
  std::copy(flags.begin(), flags.end(), scn_.flags);
  Read(Viewport(view), /*segmentation=*/false, rgb_.data(),
       depth_m != nullptr ? depth_.data() : nullptr, timings);

  Stopwatch response_time;
  ReadbackToCounts(rgb_.data(), view.width, view.height, encoding, options, &ir_counts_);
  Agc(ir_counts_, options, image);
  timings->ir_ms = response_time.ms();
  timings->rgb_ms = ir_time.ms();
  if (depth_m != nullptr) ConvertDepth(view, depth_m, timings);
}

void SceneRenderer::ConvertDepth(const CameraView& view, cv::Mat* depth_m, RenderTimings* timings) {
  Stopwatch depth_time;
  // The frustum mjv_updateScene gives fixed cameras (model units: metres).
  const double extent = m_->stat.extent;
  DepthBottomUpToMetres(depth_.data(), view.width, view.height, m_->vis.map.znear * extent,
                        m_->vis.map.zfar * extent, depth_m);
  timings->depth_ms = depth_time.ms();
}

void SceneRenderer::SaveScene() {
  scene_ngeom_ = scn_.ngeom;
  std::copy(scn_.geoms, scn_.geoms + scn_.ngeom, scene_geoms_.begin());
}

void SceneRenderer::RestoreScene() {
  std::copy(scene_geoms_.begin(), scene_geoms_.begin() + scene_ngeom_, scn_.geoms);
  scn_.ngeom = scene_ngeom_;
}

cv::Rect SceneRenderer::GeomBounds(const mjvGeom& geom, const CameraView& view) const {
  if (geom.objtype != mjOBJ_GEOM || geom.objid < 0 || geom.objid >= m_->ngeom ||
      geom.type == mjGEOM_PLANE || geom.type == mjGEOM_HFIELD) {
    return cv::Rect(0, 0, view.width, view.height);
  }
  return frustum_->ImageBounds(Vec3(geom.pos[0], geom.pos[1], geom.pos[2]),
                               m_->geom_rbound[geom.objid]);
}

void SceneRenderer::RenderSegmentation(const CameraView& view, cv::Mat* object_id, cv::Mat* depth_m,
                                       RenderTimings* timings) {
  Stopwatch segmentation_time;
  std::fill(stats_.begin(), stats_.end(), PixelStats{});
  cv::Rect rect(0, 0, view.width, view.height);
  if (object_id == nullptr) {
    // Labels only need pixels of labelled objects: their rectangle, and the
    // geoms that can cover part of it (occluders), nothing else.
    cv::Rect labelled;
    for (int i = 0; i < scene_ngeom_; ++i) {
      const int object = object_of_scene_geom_[i];
      if (object >= 0 && objects_[object].label_id != view.carrier_label_id) {
        labelled |= GeomBounds(scene_geoms_[i], view);
      }
    }
    rect = labelled;
    if (rect.empty()) {  // no labelled object can show: nothing to draw
      timings->segmentation_ms = segmentation_time.ms();
      return;
    }
  }
  int n = 0;
  for (int i = 0; i < scene_ngeom_; ++i) {
    const mjvGeom& geom = scene_geoms_[i];
    if ((GeomBounds(geom, view) & rect).empty()) continue;
    mjvGeom& drawn = scn_.geoms[n++];
    drawn = geom;
    // A finite plane's own display list is a lit grid of up to 200 x 200
    // quads (size[2] spacing) for per-vertex lighting; flat ids need none:
    // dataid -1 draws the same rectangle from MuJoCo's few-quad unit plane.
    if (geom.type == mjGEOM_PLANE && geom.size[0] > 0 && geom.size[1] > 0) drawn.dataid = -1;
  }
  scn_.ngeom = n;
  // mjr_render's segmentation mode draws flat and unlit, without skybox,
  // shadows or reflections, here into a single-sample buffer: each pixel is
  // exactly one geom's colour. Segids are unchanged by the subsetting, so
  // label_of_color_ still applies.
  Draw(view, /*segmentation=*/true, timings);
  // OpenGL rows count from the bottom.
  const mjrRect gl_rect{rect.x, view.height - rect.y - rect.height, rect.width, rect.height};
  Read(gl_rect, /*segmentation=*/true, seg_.data(), depth_m != nullptr ? depth_.data() : nullptr,
       timings);
  DecodeSegmentation(seg_.data(), rect, label_of_color_, object_id, &stats_);
  if (depth_m != nullptr) ConvertDepth(view, depth_m, timings);
  RestoreScene();
  timings->segmentation_ms = segmentation_time.ms();
}

}  // namespace uavtb::render::internal
