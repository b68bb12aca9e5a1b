// Buoyancy for models in a fluid (<option density=".."/> > 0). MuJoCo 2.2.2's fluid model
// (inertia-box, in qfrc_passive) gives viscous and quadratic drag but no buoyancy (checked
// here: a body at rest in density 1000 gets qfrc_passive = 0), so vmsim adds it:
// each body b with mass gets the constant world-frame force
//   f_b = -rho V_b g   at its centre of mass (xfrc_applied, which acts at the COM),
// V_b = the volume of the body's equivalent inertia box, the same box the drag model uses:
// side lengths s_i = sqrt(6 (I_j + I_k - I_i) / m) from the principal inertia I and mass m.
// For a body whose mass is one solid box of density rho, V_b is that box and f_b cancels its
// weight exactly (neutral buoyancy). The centre of buoyancy is the COM: no righting moment.
#pragma once

#include <mujoco/mujoco.h>

namespace vmsim {

// V_b [m^3] of body b (0 for massless bodies).
double inertiaBoxVolume(const mjModel* m, int body);

// Writes the buoyancy forces into d->xfrc_applied (force part; the torque part is left 0)
// for every body with mass, when m->opt.density > 0. xfrc_applied persists across
// mj_step, so calling this once after mj_makeData is enough. Returns the total buoyancy [N].
double applyBuoyancy(const mjModel* m, mjData* d);

}  // namespace vmsim
