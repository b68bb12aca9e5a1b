// libOSMesa, loaded on first use (dlopen, RTLD_GLOBAL so that MuJoCo finds the GL entry points
// in the process as it would in a linked library). Linked into the executable, OSMesa pulls in
// Mesa's llvmpipe with LLVM, Z3 and ICU: every vmsim command, rendering or not, spent tens of
// milliseconds loading and relocating them and running their constructors before main, a
// window in which no signal handler of vmsim's could be in place.
#pragma once

#include <GL/osmesa.h>

namespace vmsim::render {

// The OSMesa calls vmsim makes.
struct OsmesaLibrary {
  OSMesaContext (*createContextExt)(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits,
                                    OSMesaContext sharelist);
  GLboolean (*makeCurrent)(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height);
  void (*destroyContext)(OSMesaContext ctx);
  OSMesaContext (*getCurrentContext)();
};

// The library, loaded once (thread-safe). Throws std::runtime_error naming the library and
// dlopen's reason when it cannot be loaded (Debian: apt-get install libosmesa6).
const OsmesaLibrary& osmesa();

}  // namespace vmsim::render
