#include "sim/vehicles/vehicle_velocity_controller.h"

#include <algorithm>

namespace vmsim {

VehicleVelocityController::VehicleVelocityController(const mjModel* m, int dofadr,
                                                     const std::array<Thruster, 6>& thrusters, double kv, double ki)
    : dofadr_(dofadr),
      thrusters_(thrusters),
      kv_(kv),
      ki_(ki),
      inertia_(m, {dofadr, dofadr + 1, dofadr + 2, dofadr + 3, dofadr + 4, dofadr + 5}),
      acc_(static_cast<size_t>(m->nv), 0.0) {}

void VehicleVelocityController::reset() {
  integral_.setZero();
  saturated_.fill(false);
  wrench_.setZero();
}

void VehicleVelocityController::apply(mjData* d, const Vector6d& nu, const Vector6d& nu_cmd, const Eigen::Matrix3d& R,
                                      double dt) {
  const Vector6d e = nu_cmd - nu;
  for (int k = 0; k < 6; ++k) {
    if (!saturated_[static_cast<size_t>(k)]) integral_[k] += e[k] * dt;
  }
  const Vector6d a_nu = kv_ * e + ki_ * integral_;
  // Free-joint acceleration in qvel coordinates: linear part in the world frame.
  const Eigen::Vector3d a_lin = R * a_nu.head<3>();
  for (int k = 0; k < 3; ++k) {  // acc_'s other entries stay 0
    acc_[static_cast<size_t>(dofadr_ + k)] = a_lin[k];
    acc_[static_cast<size_t>(dofadr_ + 3 + k)] = a_nu[3 + k];
  }
  // tau = M acc, the free joint's rows only (M_vv a), as mj_mulM sums them
  std::array<mjtNum, 6> tau;
  inertia_.multiply(d, acc_.data(), tau.data());
  const Eigen::Vector3d f_world(tau[0], tau[1], tau[2]);
  Vector6d w;
  w.head<3>() = R.transpose() * f_world;
  for (int k = 0; k < 3; ++k) w[3 + k] = tau[static_cast<size_t>(3 + k)];
  for (int k = 0; k < 6; ++k) {
    const Thruster& t = thrusters_[static_cast<size_t>(k)];
    const double raw = w[k] / t.gear;
    const double ctrl = std::clamp(raw, t.lo, t.hi);
    saturated_[static_cast<size_t>(k)] = ctrl != raw;
    d->ctrl[t.actuator] = ctrl;
    wrench_[k] = ctrl * t.gear;
  }
}

}  // namespace vmsim
