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

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace vmsim {

// V_b [m^3] of body b (0 for massless bodies).
double inertiaBoxVolume(const mjModel* m, int body);

// The vehicle body's own buoyancy with a center of buoyancy (vehicle.buoyancy): the force
// F = rho g V along -g/|g| (world) acts at the point r_B of the body frame, so that about
// the COM r_G it has the moment (R (r_B - r_G)) x F: with r_B above r_G (r_B - r_G = GM e_z)
// and the hull rolled by phi the righting moment is rho g V GM sin(phi) (naval
// architecture's GZ = GM sin(phi)). It replaces applyBuoyancy's COM force on that body.
struct HullBuoyancy {
  int body = -1;
  double force = 0;                                  // rho g V [N]
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // r_B, body frame [m]
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();     // -g / |g|
};

// volume <= 0: the body's inertia-box volume (applyBuoyancy's, neutral for a solid box of the
// fluid's density); center empty: the COM.
HullBuoyancy hullBuoyancy(const mjModel* m, int body, double volume, const std::vector<double>& center);

// Writes the body's xfrc_applied (force and torque at its COM, world frame) for its pose in
// d (xpos, xmat, xipos: after mj_kinematics or mj_step1).
void applyHullBuoyancy(const HullBuoyancy& h, mjData* d);

// Writes the buoyancy forces into d->xfrc_applied (force part; the torque part is left 0)
// for every body with mass, when m->opt.density > 0. xfrc_applied persists across
// mj_step, so calling this once after mj_makeData is enough. Returns the total buoyancy [N].
double applyBuoyancy(const mjModel* m, mjData* d);

}  // namespace vmsim
