#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace vmsim::render {
namespace {

int autoFontScale(int height) {
  // About 1/30 of the frame height per text line (readable in a shrunk video).
  if (height <= 240) return mjFONTSCALE_50;
  if (height <= 400) return mjFONTSCALE_100;
  if (height <= 600) return mjFONTSCALE_150;
  if (height <= 900) return mjFONTSCALE_200;
  return mjFONTSCALE_250;
}

bool hasSkybox(const mjModel* m) {
  for (int t = 0; t < m->ntex; ++t) {
    if (m->tex_type[t] == mjTEXTURE_SKYBOX) return true;
  }
  return false;
}

int sceneCapacity(const mjModel* m, const SceneOptions& o) {
  // model geoms + sites/decor generously, plus one geom per trail segment and the marker.
  return 2 * (m->ngeom + m->nsite) + 100 + (o.trail_points > 0 ? o.trail_points : 0) + o.extra_geoms +
         (o.floor ? 1 + 2 * kMaxFloorLines : 0);
}

}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, const SceneOptions& options)
    : model_(m),
      options_(options),
      context_(m, options.width, options.height, options.msaa_samples,
               options.fontscale > 0 ? options.fontscale : autoFontScale(options.height)),
      camera_(makeCamera(m, options.camera)) {
  mjv_defaultOption(&options_vis_);
  mjv_defaultPerturb(&perturb_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, sceneCapacity(m, options));
  scene_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = options.reflections ? 1 : 0;
  trail_.assign(static_cast<std::size_t>(options.trail_points > 0 ? options.trail_points : 0), Eigen::Vector3d::Zero());
  overlay_labels_.reserve(256);
  overlay_values_.reserve(256);
  frame_.resize(static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()) * 3);
  fill_sky_ = options.sky && !hasSkybox(m);
  if (fill_sky_) {
    sky_rgb_.resize(frame_.size());
    sky_depth_.resize(frame_.size() / 3);
  }
}

SceneRenderer::~SceneRenderer() { mjv_freeScene(&scene_); }

void SceneRenderer::pushTrailPoint(const Eigen::Vector3d& p_world) {
  if (trail_.empty()) return;
  const std::size_t cap = trail_.size();
  if (trail_count_ < cap) {
    trail_[(trail_start_ + trail_count_) % cap] = p_world;
    ++trail_count_;
  } else {
    trail_[trail_start_] = p_world;
    trail_start_ = (trail_start_ + 1) % cap;
  }
}

void SceneRenderer::clearTrail() {
  trail_start_ = 0;
  trail_count_ = 0;
}

void SceneRenderer::setTarget(const Eigen::Vector3d& p_world) {
  target_ = p_world;
  has_target_ = true;
}

void SceneRenderer::clearTarget() { has_target_ = false; }

void SceneRenderer::setFrameAxes(const Eigen::Vector3d& target_p, const Eigen::Matrix3d& target_R,
                                 const Eigen::Vector3d& ee_p, const Eigen::Matrix3d& ee_R) {
  axes_p_[0] = target_p;
  axes_R_[0] = target_R;
  axes_p_[1] = ee_p;
  axes_R_[1] = ee_R;
  has_axes_ = true;
}

void SceneRenderer::clearFrameAxes() { has_axes_ = false; }

void SceneRenderer::setOverlay(const std::vector<std::pair<std::string, std::string>>& lines) {
  overlay_labels_.clear();
  overlay_values_.clear();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) {
      overlay_labels_ += '\n';
      overlay_values_ += '\n';
    }
    overlay_labels_ += lines[i].first;
    overlay_values_ += lines[i].second;
  }
}

mjvGeom* SceneRenderer::nextGeom() {
  if (scene_.ngeom >= scene_.maxgeom) return nullptr;
  return scene_.geoms + scene_.ngeom;
}

void SceneRenderer::addTrailGeoms() {
  const std::size_t cap = trail_.size();
  for (std::size_t i = 1; i < trail_count_; ++i) {
    const Eigen::Vector3d& a = trail_[(trail_start_ + i - 1) % cap];
    const Eigen::Vector3d& b = trail_[(trail_start_ + i) % cap];
    if ((b - a).squaredNorm() < 1e-16) continue;  // no direction for a zero-length segment
    mjvGeom* g = nextGeom();
    if (g == nullptr) return;
    // Older segments fade towards grey: age 0 (oldest) .. 1 (newest).
    const float age = static_cast<float>(i) / static_cast<float>(trail_count_ - 1);
    const float fade = 0.35f + 0.65f * age;
    float rgba[4];
    for (int c = 0; c < 3; ++c) {
      rgba[c] = options_.trail_rgba[c] * fade + 0.5f * (1.0f - fade);
    }
    rgba[3] = options_.trail_rgba[3];
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(g, mjGEOM_LINE, options_.trail_width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    g->category = mjCAT_DECOR;
    g->emission = 0.3f;
    ++scene_.ngeom;
  }
}

void SceneRenderer::addTargetGeom() {
  if (!has_target_) return;
  mjvGeom* g = nextGeom();
  if (g == nullptr) return;
  const mjtNum size[3] = {options_.target_marker_radius, options_.target_marker_radius, options_.target_marker_radius};
  const mjtNum pos[3] = {target_.x(), target_.y(), target_.z()};
  mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, options_.target_rgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.2f;
  ++scene_.ngeom;
}

void SceneRenderer::addAxesGeoms() {
  if (!has_axes_) return;
  const double len = options_.axes_length;
  for (int f = 0; f < 2; ++f) {
    const float alpha = f == 0 ? 0.45f : 1.0f;  // target translucent, end effector opaque
    for (int a = 0; a < 3; ++a) {
      mjvGeom* g = nextGeom();
      if (g == nullptr) return;
      float rgba[4] = {0.15f, 0.15f, 0.15f, alpha};
      rgba[a] = 0.95f;
      const Eigen::Vector3d from = axes_p_[f];
      const Eigen::Vector3d to = from + len * axes_R_[f].col(a);
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
      mjv_makeConnector(g, mjGEOM_LINE, f == 0 ? 4.0 : 6.0, from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
      g->category = mjCAT_DECOR;
      g->emission = 0.3f;
      ++scene_.ngeom;
    }
  }
}

void SceneRenderer::addFloorGeoms() {
  if (!options_.floor) return;
  const double half = options_.floor_half, z = options_.floor_z;
  const double cx = options_.floor_center[0], cy = options_.floor_center[1];
  mjvGeom* plane = nextGeom();
  if (plane == nullptr) return;
  const mjtNum size[3] = {half, half, options_.floor_spacing};
  const mjtNum pos[3] = {cx, cy, z};
  mjv_initGeom(plane, mjGEOM_PLANE, size, pos, nullptr, options_.floor_rgba);
  plane->category = mjCAT_DECOR;
  plane->emission = 0.5f;  // light grey under a lone headlight too (a URDF has no lights)
  ++scene_.ngeom;
  // Grid lines on the lines x = k * spacing and y = k * spacing (world-fixed, so the floor does
  // not slide when the framing changes), just above the plane.
  const double step = std::max(options_.floor_spacing, 2.0 * half / (kMaxFloorLines - 1));
  const double lift = 1e-3 * std::max(half, 1.0);
  for (int axis = 0; axis < 2; ++axis) {
    const double c = axis == 0 ? cx : cy;
    for (double u = std::ceil((c - half) / step) * step; u <= c + half; u += step) {
      mjvGeom* g = nextGeom();
      if (g == nullptr) return;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, options_.floor_line_rgba);
      if (axis == 0) {
        mjv_makeConnector(g, mjGEOM_LINE, 1.0, u, cy - half, z + lift, u, cy + half, z + lift);
      } else {
        mjv_makeConnector(g, mjGEOM_LINE, 1.0, cx - half, u, z + lift, cx + half, u, z + lift);
      }
      g->category = mjCAT_DECOR;
      ++scene_.ngeom;
    }
  }
}

void SceneRenderer::fillSky() {
  // Pixels at the far plane show nothing: give them the sky gradient (row 0 is the bottom).
  const mjrRect viewport = context_.viewport();
  mjr_readPixels(sky_rgb_.data(), sky_depth_.data(), viewport, context_.mjr());
  const int w = width(), h = height();
  for (int y = 0; y < h; ++y) {
    const float s = h > 1 ? static_cast<float>(y) / static_cast<float>(h - 1) : 1.0f;  // 0 bottom .. 1 top
    std::uint8_t rgb[3];
    for (int c = 0; c < 3; ++c) {
      const float v = options_.sky_bottom_rgb[c] + s * (options_.sky_top_rgb[c] - options_.sky_bottom_rgb[c]);
      rgb[c] = static_cast<std::uint8_t>(std::lround(255.0f * std::min(1.0f, std::max(0.0f, v))));
    }
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (sky_depth_[i] < 1.0f) continue;
      std::memcpy(&sky_rgb_[3 * i], rgb, 3);
    }
  }
  mjr_drawPixels(sky_rgb_.data(), nullptr, viewport, context_.mjr());
}

void SceneRenderer::snapCamera(const mjData* d) {
  // mjCAMERA_TRACKING moves lookat a fraction of the way to the body each frame (smooth
  // but lagging); start it on the body so the first frames are already centred.
  if (camera_.type == mjCAMERA_TRACKING && camera_.trackbodyid >= 0) {
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = d->subtree_com[3 * camera_.trackbodyid + i];
  }
  camera_snapped_ = true;
}

const std::uint8_t* SceneRenderer::render(mjData* d) {
  context_.makeCurrent();
  if (!camera_snapped_) snapCamera(d);
  mjv_updateScene(model_, d, &options_vis_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  addFloorGeoms();
  addTrailGeoms();
  addTargetGeom();
  addAxesGeoms();
  const mjrRect viewport = context_.viewport();
  mjr_render(viewport, &scene_, context_.mjr());
  if (fill_sky_) fillSky();
  if (!overlay_labels_.empty()) {
    mjr_overlay(mjFONT_NORMAL, options_.overlay_grid, viewport, overlay_labels_.c_str(), overlay_values_.c_str(),
                context_.mjr());
  }
  context_.readRgb(frame_.data());
  return frame_.data();
}

std::vector<std::pair<std::string, std::string>> runOverlay(double t, double pos_err, const std::string& gains,
                                                            const std::string& method) {
  char time_text[64];
  char err_text[64];
  std::snprintf(time_text, sizeof(time_text), "%.3f s", t);
  std::snprintf(err_text, sizeof(err_text), "%.4f m", pos_err);
  return {{"time", time_text}, {"pos error", err_text}, {"gains", gains}, {"method", method}};
}

}  // namespace vmsim::render
