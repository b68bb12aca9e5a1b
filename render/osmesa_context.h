// Headless OpenGL (OSMesa) context with a MuJoCo mjrContext rendering to an offscreen buffer.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

namespace vmsim::render {

// One OSMesa GL context plus the mjrContext (textures, fonts, offscreen framebuffer of
// width x height pixels with `msaa_samples` multisamples) built for model `m`.
// Several may exist in one process; each is used by one thread at a time, and every
// public call first makes this context current (OSMesaMakeCurrent).
class OsmesaContext {
 public:
  // `m` is only read during construction (offwidth/offheight/offsamples are overridden on
  // a private copy). fontscale: mjFONTSCALE_50/100/150/... Throws std::runtime_error if
  // OSMesa or the offscreen framebuffer cannot be created at the requested size.
  OsmesaContext(const mjModel* m, int width, int height, int msaa_samples = 4, int fontscale = mjFONTSCALE_100);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds this GL context to the calling thread and selects the offscreen buffer.
  void makeCurrent();

  // The MuJoCo render context (valid while this object lives); call makeCurrent() first.
  mjrContext* mjr() { return &con_; }
  // Full offscreen viewport: {0, 0, width, height} in pixels, origin at the bottom left.
  mjrRect viewport() const { return mjrRect{0, 0, width_, height_}; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Reads the offscreen buffer into `rgb` (width*height*3 bytes) with rows top-down
  // (mjr_readPixels gives bottom-up rows; this flips them). No allocation.
  void readRgb(std::uint8_t* rgb);

 private:
  int width_;
  int height_;
  void* gl_ = nullptr;                   // OSMesaContext
  std::vector<std::uint8_t> gl_buffer_;  // small default framebuffer for OSMesaMakeCurrent
  std::vector<std::uint8_t> bottom_up_;  // width*height*3, as read from GL
  mjrContext con_;
};

}  // namespace vmsim::render
