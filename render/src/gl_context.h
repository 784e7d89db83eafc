// The process's OpenGL context for off-screen rendering (private to render/).
#pragma once

#include "uavtb/core/status.h"

namespace uavtb::render::internal {

// Makes the process's OSMesa context current on the calling thread, creating
// it on first use. Every mjr_* call must follow a successful call of this.
// Returns the creation error (the same one on every call) if OSMesa failed.
Status MakeGlContextCurrent();

}  // namespace uavtb::render::internal
