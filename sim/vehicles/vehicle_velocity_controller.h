// Dynamic mode's velocity controller of a floating base, run at every physics step (between
// mj_step1 and mj_step2). nu = [v_b; w_b] is the body-frame twist (6), R the vehicle's
// orientation, M_vv the 6 x 6 free-joint block of MuJoCo's mass matrix (it includes the
// arm's inertia carried along):
//   e = nu_cmd - nu,  a_nu = kv e + ki integral(e) dt                       (body frame)
//   tau = M_vv [R a_v; a_w]     generalized force on the free joint (qvel coordinates:
//                               world force at the body origin; body-frame torque)
//   wrench_b = [R^T tau_lin; tau_ang]   the body wrench asked of the thrusters
//   u = allocation of wrench_b's commanded rows (core/control/thrust_allocation.h): exact
//       within every ctrlrange when attainable, else the largest multiple s wrench_b (s < 1)
//   thrust f: f = u, or with a time constant T > 0 the first-order lag
//       f += (u - f) (1 - exp(-h / T)) per physics step h (exact for u held over h);
//       ctrl = f (so f stays within the ctrlrange: a convex combination of values in it).
// No bias, buoyancy or drag compensation and no feedforward of the arm's reaction: drag
// and the arm's motion disturb the vehicle and the integral term takes them out. While the
// allocation scales the wrench down (s < 1 at the previous step) the integral is frozen
// (anti-windup). With M scaling the closed loop is ~ first order with bandwidth kv.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/control/thrust_allocation.h"
#include "core/kinematics/vehicle_pose.h"
#include "sim/drives/mass_matrix_rows.h"
#include "sim/vehicles/thrusters.h"

namespace vmsim {

struct VelocityLoopSettings {
  double kv = 10, ki = 25;          // [1/s], [1/s^2]
  std::vector<double> weights;      // allocation weights, one per thruster; empty = all 1
  double time_constant = 0;         // [s] thrust lag; 0 = none
  std::array<bool, 6> commanded{};  // the wrench rows the allocation reproduces (actuated by B)
};

class VehicleVelocityController {
 public:
  VehicleVelocityController(const mjModel* m, int dofadr, const ThrusterLayout& thrusters,
                            const VelocityLoopSettings& s);
  void reset();
  // nu (measured) and nu_cmd: body twists (6); R: vehicle orientation. Writes d->ctrl.
  void apply(mjData* d, const Vector6d& nu, const Vector6d& nu_cmd, const Eigen::Matrix3d& R, double dt);
  const Vector6d& lastWrench() const { return wrench_; }           // body frame [N; N m]: B f
  const Eigen::VectorXd& lastThrust() const { return thrust_; }    // f, per thruster (ctrl units)
  const Eigen::VectorXd& lastCommand() const { return command_; }  // u, the allocation before the lag
  const Vector6d& lastWanted() const { return wanted_full_; }      // the loop's wrench before allocation
  double lastScale() const { return scale_; }                      // s of the last allocation
  bool lastAtBound() const { return at_bound_; }                   // some thrust at a bound of its range
  // The largest |f_j| / (the bound on f_j's side) since reset(), over the thrusters with a range.
  double maxThrustFraction() const { return max_fraction_; }

 private:
  int dofadr_;
  ThrusterLayout thrusters_;
  double kv_, ki_, time_constant_;
  std::vector<int> rows_;  // the commanded rows of the wrench
  ThrustAllocator allocator_;
  Vector6d integral_ = Vector6d::Zero();
  bool scaled_ = false, at_bound_ = false;
  double scale_ = 1.0, max_fraction_ = 0.0;
  Vector6d wrench_ = Vector6d::Zero(), wanted_full_ = Vector6d::Zero();
  Eigen::VectorXd wanted_, command_, thrust_;  // wrench rows (k), allocated u (m), thrust f (m)
  MassMatrixRows inertia_;                     // M's free-joint rows
  std::vector<mjtNum> acc_;                    // nv: the free joint's entries set, the others 0
};

}  // namespace vmsim
