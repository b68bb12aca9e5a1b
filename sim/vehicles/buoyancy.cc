#include "sim/vehicles/buoyancy.h"

#include <algorithm>
#include <cmath>

namespace vmsim {

double inertiaBoxVolume(const mjModel* m, int b) {
  const double mass = m->body_mass[b];
  if (mass < mjMINVAL) return 0.0;
  const mjtNum* I = m->body_inertia + 3 * b;
  double v = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double s2 = 6.0 * (I[(i + 1) % 3] + I[(i + 2) % 3] - I[i]) / mass;
    v *= std::sqrt(std::max(s2, 0.0));
  }
  return v;
}

HullBuoyancy hullBuoyancy(const mjModel* m, int body, double volume, const std::vector<double>& center) {
  HullBuoyancy h;
  h.body = body;
  const Eigen::Vector3d g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  const double V = volume > 0 ? volume : inertiaBoxVolume(m, body);
  h.force = m->opt.density * g.norm() * V;
  if (g.norm() > 0) h.up = -g / g.norm();
  const mjtNum* ipos = m->body_ipos + 3 * body;
  h.center = center.size() == 3 ? Eigen::Vector3d(center[0], center[1], center[2])
                                : Eigen::Vector3d(ipos[0], ipos[1], ipos[2]);
  return h;
}

void applyHullBuoyancy(const HullBuoyancy& h, mjData* d) {
  const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * h.body), com(d->xipos + 3 * h.body);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * h.body);
  const Eigen::Vector3d f = h.force * h.up;
  const Eigen::Vector3d torque = (p + R * h.center - com).cross(f);
  for (int k = 0; k < 3; ++k) {
    d->xfrc_applied[6 * h.body + k] = f[k];
    d->xfrc_applied[6 * h.body + 3 + k] = torque[k];
  }
}

double applyBuoyancy(const mjModel* m, mjData* d) {
  if (!(m->opt.density > 0)) return 0.0;
  double total = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    const double rv = m->opt.density * inertiaBoxVolume(m, b);
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * b + k] = -rv * m->opt.gravity[k];
    total += rv * std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] + m->opt.gravity[1] * m->opt.gravity[1] +
                            m->opt.gravity[2] * m->opt.gravity[2]);
  }
  return total;
}

}  // namespace vmsim
