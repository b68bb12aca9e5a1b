#include "render/framing.h"

#include <algorithm>
#include <cmath>

#include "core/control/target.h"

namespace vmsim::render {
namespace {

// The centre and half-sizes of geom g's shape in its own frame.
void localBox(const mjModel* m, int g, Eigen::Vector3d* center, Eigen::Vector3d* half) {
  const mjtNum* s = m->geom_size + 3 * g;
  center->setZero();
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: *half = Eigen::Vector3d::Constant(s[0]); return;
    case mjGEOM_CAPSULE: *half = Eigen::Vector3d(s[0], s[0], s[1] + s[0]); return;
    case mjGEOM_CYLINDER: *half = Eigen::Vector3d(s[0], s[0], s[1]); return;
    case mjGEOM_ELLIPSOID:
    case mjGEOM_BOX: *half = Eigen::Vector3d(s[0], s[1], s[2]); return;
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      if (mesh >= 0 && m->mesh_vertnum[mesh] > 0) {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
        const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        for (int i = 0; i < m->mesh_vertnum[mesh]; ++i, v += 3) {
          const Eigen::Vector3d p(v[0], v[1], v[2]);
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        *center = 0.5 * (lo + hi);
        *half = 0.5 * (hi - lo);
        return;
      }
      break;
    }
    default: break;
  }
  *half = Eigen::Vector3d::Constant(m->geom_rbound[g]);  // height fields, empty meshes
}

}  // namespace

void Box::add(const Eigen::Vector3d& p, double r) {
  if (!p.allFinite() || !std::isfinite(r)) return;
  lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
  hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
}

void Box::add(const Box& b) {
  if (b.empty()) return;
  lo = lo.cwiseMin(b.lo);
  hi = hi.cwiseMax(b.hi);
}

Box geomBox(const mjModel* m, const mjData* d, int g) {
  Eigen::Vector3d c, h;
  localBox(m, g, &c, &h);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
  const Eigen::Vector3d pos(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  const Eigen::Vector3d wc = pos + R * c;
  const Eigen::Vector3d wh = R.cwiseAbs() * h;
  Box b;
  if (!wc.allFinite() || !wh.allFinite()) return b;
  b.lo = wc - wh;
  b.hi = wc + wh;
  return b;
}

Box robotBox(const mjModel* m, const mjData* d, int skip_body) {
  Box box;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || b == skip_body || m->geom_type[g] == mjGEOM_PLANE) continue;
    box.add(geomBox(m, d, g));
  }
  return box;
}

mjvCamera fitCamera(const mjModel* m, const Box& box, double azimuth, double elevation, double aspect, double margin) {
  mjvCamera cam;
  mjv_defaultFreeCamera(m, &cam);
  if (box.empty()) return cam;
  const double az = azimuth * M_PI / 180.0, el = elevation * M_PI / 180.0;
  const Eigen::Vector3d fwd(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  const Eigen::Vector3d right = fwd.cross(up);
  const double keep = 1.0 - std::min(std::max(margin, 0.0), 0.45);
  const double tan_v = std::tan(0.5 * m->vis.global.fovy * M_PI / 180.0) * keep;
  const double tan_h = tan_v * std::max(aspect, 1e-3);
  const double znear = m->vis.map.znear * m->stat.extent;
  const Eigen::Vector3d center = box.center();
  double distance = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) ? box.hi.x() : box.lo.x(), (k & 2) ? box.hi.y() : box.lo.y(),
                                 (k & 4) ? box.hi.z() : box.lo.z());
    const Eigen::Vector3d v = corner - center;
    const double z = v.dot(fwd);  // depth beyond the lookat
    distance =
        std::max({distance, std::abs(v.dot(right)) / tan_h - z, std::abs(v.dot(up)) / tan_v - z, 2.0 * znear - z});
  }
  for (int a = 0; a < 3; ++a) cam.lookat[a] = center[a];
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  cam.distance = std::max(distance, 1e-3);
  return cam;
}

Box targetPathBox(const Config& config, double radius) {
  Box box;
  const Target target(config.target);
  constexpr int kSamples = 200;
  for (int i = 0; i <= kSamples; ++i) box.add(target.at(config.sim.duration * i / kSamples).p, radius);
  return box;
}

int targetBody(const Plant& plant) {
  const mjModel* m = plant.model();
  if (plant.targetMocapId() < 0) return -1;
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_mocapid[b] == plant.targetMocapId()) return b;
  }
  return -1;
}

RunFraming::~RunFraming() {
  if (data_ != nullptr) mj_deleteData(data_);
}

void RunFraming::onStart(const Plant& plant, const Config& config) {
  model_ = plant.model();
  if (data_ != nullptr) mj_deleteData(data_);
  data_ = mj_makeData(model_);
  skip_body_ = targetBody(plant);
  box_ = targetPathBox(config, target_radius_);  // also the part no tick reaches: a run that ends early
  addState(plant);
}

void RunFraming::onTick(const Plant& plant, const TickRecord& tick) {
  if (data_ == nullptr) return;
  box_.add(tick.target.p, target_radius_);
  addState(plant);
}

void RunFraming::addState(const Plant& plant) {
  const mjData* src = plant.data();
  const mjModel* m = model_;
  std::copy(src->qpos, src->qpos + m->nq, data_->qpos);
  std::copy(src->mocap_pos, src->mocap_pos + 3 * m->nmocap, data_->mocap_pos);
  std::copy(src->mocap_quat, src->mocap_quat + 4 * m->nmocap, data_->mocap_quat);
  mj_kinematics(m, data_);
  box_.add(robotBox(m, data_, skip_body_));
}

}  // namespace vmsim::render
