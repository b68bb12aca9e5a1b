// Dynamic mode's velocity controller of a floating base, run at every physics step (between
// mj_step1 and mj_step2). nu = [v_b; w_b] is the body-frame twist (6), R the vehicle's
// orientation, M_vv the 6 x 6 free-joint block of MuJoCo's mass matrix (it includes the
// arm's inertia carried along):
//   e = nu_cmd - nu,  a_nu = kv e + ki integral(e) dt                       (body frame)
//   tau = M_vv [R a_v; a_w]     generalized force on the free joint (qvel coordinates:
//                               world force at the body origin; body-frame torque)
//   wrench_b = [R^T tau_lin; tau_ang]  -> thruster ctrl (surge, sway, heave, roll, pitch, yaw)
// No bias, buoyancy or drag compensation and no feedforward of the arm's reaction: drag
// and the arm's motion disturb the vehicle and the integral term takes them out. Each
// thruster is clipped to its ctrlrange; the integral of a saturated axis is frozen
// (anti-windup). With M scaling the closed loop is ~ first order with bandwidth kv.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/kinematics/vehicle_pose.h"
#include "sim/drives/mass_matrix_rows.h"

namespace vmsim {

struct Thruster {
  int actuator = -1;               // MuJoCo actuator id
  double gear = 1.0;               // wrench component per unit ctrl
  double lo = -1e300, hi = 1e300;  // ctrl range
};

class VehicleVelocityController {
 public:
  // thrusters[k]: the actuator producing body wrench component k (0..2 force, 3..5 torque).
  VehicleVelocityController(const mjModel* m, int dofadr, const std::array<Thruster, 6>& thrusters, double kv,
                            double ki);
  void reset();
  // nu (measured) and nu_cmd: body twists (6); R: vehicle orientation. Writes d->ctrl.
  void apply(mjData* d, const Vector6d& nu, const Vector6d& nu_cmd, const Eigen::Matrix3d& R, double dt);
  const Vector6d& lastWrench() const { return wrench_; }  // body frame [N; N m], after clipping

 private:
  int dofadr_;
  std::array<Thruster, 6> thrusters_;
  double kv_, ki_;
  Vector6d integral_ = Vector6d::Zero();
  std::array<bool, 6> saturated_{};
  Vector6d wrench_ = Vector6d::Zero();
  MassMatrixRows inertia_;   // M's free-joint rows
  std::vector<mjtNum> acc_;  // nv: the free joint's entries set, the others 0
};

}  // namespace vmsim
