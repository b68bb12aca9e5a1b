#include "render/osmesa_context.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "render/osmesa_library.h"

namespace vmsim::render {
namespace {

constexpr int kDefaultBufferSide = 16;  // OSMesa window buffer; we render offscreen (FBO)

OSMesaContext asOsmesa(void* p) { return static_cast<OSMesaContext>(p); }

}  // namespace

OsmesaContext::OsmesaContext(const mjModel* m, int width, int height, int msaa_samples, int fontscale)
    : width_(width), height_(height) {
  if (m == nullptr) throw std::runtime_error("OsmesaContext: model is null");
  if (width <= 0 || height <= 0 || msaa_samples < 0) {
    std::ostringstream msg;
    msg << "OsmesaContext: bad offscreen size " << width << "x" << height << " or samples " << msaa_samples;
    throw std::runtime_error(msg.str());
  }
  OSMesaContext gl = osmesa().createContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (gl == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  gl_ = gl;
  gl_buffer_.assign(static_cast<std::size_t>(kDefaultBufferSide * kDefaultBufferSide * 4), 0);
  if (!osmesa().makeCurrent(gl, gl_buffer_.data(), GL_UNSIGNED_BYTE, kDefaultBufferSide, kDefaultBufferSide)) {
    osmesa().destroyContext(gl);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  // The offscreen size is read from the model at mjr_makeContext: use a private copy.
  mjModel* sized = mj_copyModel(nullptr, m);
  sized->vis.global.offwidth = width;
  sized->vis.global.offheight = height;
  sized->vis.quality.offsamples = msaa_samples;
  mjr_defaultContext(&con_);
  mjr_makeContext(sized, &con_, fontscale);
  mj_deleteModel(sized);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth != width || con_.offHeight != height) {
    std::ostringstream msg;
    msg << "OsmesaContext: offscreen buffer " << width << "x" << height << " unavailable (got " << con_.offWidth << "x"
        << con_.offHeight << ")";
    mjr_freeContext(&con_);
    osmesa().destroyContext(gl);
    throw std::runtime_error(msg.str());
  }
  bottom_up_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
}

OsmesaContext::~OsmesaContext() {
  OSMesaContext gl = asOsmesa(gl_);
  osmesa().makeCurrent(gl, gl_buffer_.data(), GL_UNSIGNED_BYTE, kDefaultBufferSide, kDefaultBufferSide);
  mjr_freeContext(&con_);
  osmesa().destroyContext(gl);
}

void OsmesaContext::makeCurrent() {
  OSMesaContext gl = asOsmesa(gl_);
  if (osmesa().getCurrentContext() != gl) {
    if (!osmesa().makeCurrent(gl, gl_buffer_.data(), GL_UNSIGNED_BYTE, kDefaultBufferSide, kDefaultBufferSide)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
}

void OsmesaContext::readRgb(std::uint8_t* rgb) {
  makeCurrent();
  mjr_readPixels(bottom_up_.data(), nullptr, viewport(), &con_);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgb + static_cast<std::size_t>(y) * row,
                bottom_up_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }
}

}  // namespace vmsim::render
