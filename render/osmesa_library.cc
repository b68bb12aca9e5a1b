#include "render/osmesa_library.h"

#include <stdexcept>
#include <string>

#include <dlfcn.h>

namespace vmsim::render {
namespace {

// Debian 12's libosmesa6, then the development link the build found.
constexpr const char* kNames[] = {"libOSMesa.so.8", VMSIM_OSMESA_LIBRARY_PATH};

template <typename F>
void bind(void* library, const char* name, F* fn) {
  void* symbol = ::dlsym(library, name);
  if (symbol == nullptr) throw std::runtime_error(std::string("libOSMesa has no ") + name);
  *fn = reinterpret_cast<F>(symbol);
}

OsmesaLibrary load() {
  void* library = nullptr;
  std::string why;
  for (const char* name : kNames) {
    library = ::dlopen(name, RTLD_NOW | RTLD_GLOBAL);  // kept for the life of the process
    if (library != nullptr) break;
    const char* error = ::dlerror();
    why += std::string(why.empty() ? "" : "; ") + (error ? error : name);
  }
  if (library == nullptr) {
    throw std::runtime_error("cannot load OSMesa for offscreen rendering (Debian: apt-get install libosmesa6): " + why);
  }
  OsmesaLibrary l{};
  bind(library, "OSMesaCreateContextExt", &l.createContextExt);
  bind(library, "OSMesaMakeCurrent", &l.makeCurrent);
  bind(library, "OSMesaDestroyContext", &l.destroyContext);
  bind(library, "OSMesaGetCurrentContext", &l.getCurrentContext);
  return l;
}

}  // namespace

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary library = load();  // a failed load throws again on the next call
  return library;
}

}  // namespace vmsim::render
