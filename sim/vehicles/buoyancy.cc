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
