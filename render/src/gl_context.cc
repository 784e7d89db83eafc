// One OSMesa context per process.
//
// Why OSMesa: MuJoCo's renderer (mjr_*) issues OpenGL calls and needs a
// current GL context; the testbed runs headless (CI, batch datagen) with no
// display or GPU, so Mesa's software rasteriser (llvmpipe) provides one that
// renders into client memory. MuJoCo draws into its own off-screen
// framebuffer object (mjFB_OFFSCREEN, sized by <visual><global offwidth
// offheight>), so the OSMesa window buffer only has to exist, not to be large.
//
// Why one per process, never destroyed: every Renderer's mjrContext (meshes,
// textures, FBOs) lives in this GL context; sharing it lets several Renderers
// coexist and avoids re-creating the llvmpipe context per run. It is
// intentionally leaked at exit: destroying it from a static destructor could
// run before a Renderer held elsewhere frees its mjrContext, and the OS
// reclaims it anyway.
#include "gl_context.h"

#include <GL/osmesa.h>

#include <vector>

namespace uavtb::render::internal {
namespace {

// The OSMesa window buffer; MuJoCo never draws into it (see above).
constexpr int kWindowSize = 16;

struct GlContext {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window_rgba;
  Status status;
};

GlContext* CreateGlContext() {
  auto* gl = new GlContext;  // leaked on purpose, see the file comment
  // RGBA colour, 24-bit depth, 8-bit stencil (MuJoCo's reflections use the
  // stencil), no accumulation buffer, no sharing.
  gl->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl->context == nullptr) {
    gl->status = Status::Error("render: OSMesaCreateContextExt failed (is libOSMesa installed?)");
    return gl;
  }
  gl->window_rgba.assign(4 * kWindowSize * kWindowSize, 0);
  if (!OSMesaMakeCurrent(gl->context, gl->window_rgba.data(), GL_UNSIGNED_BYTE, kWindowSize,
                         kWindowSize)) {
    gl->status = Status::Error("render: OSMesaMakeCurrent failed");
  }
  return gl;
}

}  // namespace

Status MakeGlContextCurrent() {
  static GlContext* const gl = CreateGlContext();  // thread-safe lazy init
  if (!gl->status.ok()) return gl->status;
  // Cheap when already current; needed when another library or thread
  // changed the current context in between.
  if (OSMesaGetCurrentContext() != gl->context &&
      !OSMesaMakeCurrent(gl->context, gl->window_rgba.data(), GL_UNSIGNED_BYTE, kWindowSize,
                         kWindowSize)) {
    return Status::Error("render: OSMesaMakeCurrent failed");
  }
  return Status::Ok();
}

}  // namespace uavtb::render::internal
