// Dynamic mode's low-level joint velocity controller, run at every physics step:
//   tau = qfrc_bias + M(q) (kv (q_dot_cmd - q_dot) + ki * integral(q_dot_cmd - q_dot) dt)
// applied through qfrc_applied on the controlled arm DOFs. The mass-matrix scaling makes
// kv [1/s] and ki [1/s^2] independent of the arm's inertia (closed loop ~ first order,
// bandwidth ~ kv). tau is clipped to +-torque_limit. Needs mj_step1 (bias and M at the
// current state) before, and mj_step2 after.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/config/config.h"
#include "sim/drives/mass_matrix_rows.h"
#include "sim/plant.h"

namespace vmsim {

class JointVelocityController {
 public:
  JointVelocityController(const LowLevelConfig& config, const Plant& plant);
  void reset();
  // Writes qfrc_applied for the arm DOFs from the command (size armDof) and the state.
  void apply(Plant* plant, const Eigen::VectorXd& qdot_cmd, double dt);
  // The same torques (size armDof, clipped), for a drive that sends them through motors.
  void torques(Plant* plant, const Eigen::VectorXd& qdot_cmd, double dt, Eigen::VectorXd* tau);

 private:
  LowLevelConfig config_;
  Eigen::VectorXd integral_;  // armDof
  Eigen::VectorXd applied_;   // armDof: the torques apply() writes
  MassMatrixRows inertia_;    // M's arm rows
  std::vector<mjtNum> acc_;   // nv: the arm's entries set, the others 0
  std::vector<mjtNum> tau_;   // armDof: M acc, the arm's rows
};

}  // namespace vmsim
