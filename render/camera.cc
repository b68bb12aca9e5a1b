#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vmsim::render {
namespace {

constexpr double kUnset = 1e299;

std::string listNames(const mjModel* m, int type, int count) {
  std::string names;
  for (int i = 0; i < count; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (name == nullptr || name[0] == '\0') continue;
    if (!names.empty()) names += ", ";
    names += name;
  }
  return names.empty() ? "(none)" : names;
}

// A distance [m] that frames the tracked body's subtree (e.g. vehicle + arm) at the model's
// reference pose: 3.5 x its bounding radius, at least 1 m, at most `whole_scene`.
double followDistance(const mjModel* m, int body, double whole_scene) {
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  double radius = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != body) b = m->body_parentid[b];
    if (b != body || m->geom_type[g] == mjGEOM_PLANE) continue;
    const mjtNum* c = d->geom_xpos + 3 * g;
    const mjtNum* o = d->xpos + 3 * body;
    const double dist =
        std::sqrt((c[0] - o[0]) * (c[0] - o[0]) + (c[1] - o[1]) * (c[1] - o[1]) + (c[2] - o[2]) * (c[2] - o[2]));
    radius = std::max(radius, dist + m->geom_rbound[g]);
  }
  mj_deleteData(d);
  return std::min(std::max(3.5 * radius, 1.0), std::max(whole_scene, 1.0));
}

}  // namespace

CameraSpec parseCameraSpec(const std::string& text) {
  CameraSpec spec;
  if (text == "free" || text.empty()) {
    spec.mode = CameraMode::kFree;
  } else if (text.rfind("follow:", 0) == 0) {
    spec.mode = CameraMode::kFollow;
    spec.name = text.substr(7);
    if (spec.name.empty()) throw std::runtime_error("camera 'follow:' needs a body name");
  } else if (text == "follow") {
    throw std::runtime_error("camera 'follow' needs a body: use 'follow:<body>'");
  } else {
    spec.mode = CameraMode::kNamed;
    spec.name = text;
  }
  return spec;
}

mjvCamera makeCamera(const mjModel* m, const CameraSpec& spec) {
  mjvCamera cam;
  mjv_defaultFreeCamera(m, &cam);  // lookat = stat.center, distance = 1.5 * stat.extent
  switch (spec.mode) {
    case CameraMode::kFree: break;
    case CameraMode::kFollow: {
      const int body = mj_name2id(m, mjOBJ_BODY, spec.name.c_str());
      if (body < 0) {
        throw std::runtime_error("camera follow: body '" + spec.name +
                                 "' not found; bodies are: " + listNames(m, mjOBJ_BODY, m->nbody));
      }
      cam.type = mjCAMERA_TRACKING;
      cam.trackbodyid = body;
      cam.elevation = -20.0;
      cam.distance = followDistance(m, body, cam.distance);
      break;
    }
    case CameraMode::kNamed: {
      const int id = mj_name2id(m, mjOBJ_CAMERA, spec.name.c_str());
      if (id < 0) {
        throw std::runtime_error("camera '" + spec.name +
                                 "' not found; choose 'free', 'follow:<body>' or one of the "
                                 "model's cameras: " +
                                 listNames(m, mjOBJ_CAMERA, m->ncam));
      }
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = id;
      break;
    }
  }
  if (spec.distance > 0.0) cam.distance = spec.distance;
  if (spec.azimuth < kUnset) cam.azimuth = spec.azimuth;
  if (spec.elevation < kUnset) cam.elevation = spec.elevation;
  return cam;
}

}  // namespace vmsim::render
