// Manipulability: ascend w = sqrt(det(J_t J_t^T)) of the ee task (Yoshikawa), with J_t the
// task rows (core/kinematics/task_space.h) of the arm's columns of the ee twist Jacobian:
//   e = grad_q w (n_arm),  J = [0_{n_arm x nnu}  I_{n_arm}],  x = K grad_q w
// (the projected-gradient method as a task; below the ee task only the null-space part acts).
// The gradient is analytic: dw/dq_k = w sum(((J_t J_t^T)^-1 J_t) .* dJ_t/dq_k), with the
// derivative of each twist column c of a serial chain (columns in chain order) from J itself:
//   k <= c, k revolute (axis z_k = J_w,k): dJ_c/dq_k = [z_k x J_v,c; z_k x J_w,c]; k prismatic: 0
//   k >  c:                                 dJ_c/dq_k = [J_w,c x J_v,k; 0].
// errorNorm() = |grad_q w| (zero at a maximum); w itself is manipulability().
#pragma once

#include <vector>

#include <Eigen/Cholesky>

#include "core/tasks/task.h"

namespace vmsim {

// w and dw/dq (n_arm) of the task rows of J_arm (6 x n_arm, world, linear first, columns in
// chain order); gradient zero where w < 1e-12 (not differentiable there).
double manipulabilityGradient(TaskSpace space, const Eigen::Ref<const Matrix6Xd>& J_arm,
                              const std::vector<bool>& revolute, Eigen::VectorXd* grad);

class ManipulabilityTask final : public Task {
 public:
  ManipulabilityTask(const TaskModel& model, TaskSpace space, const Eigen::VectorXd& gain);
  void update(const TaskInputs& in) override;
  double manipulability() const { return w_; }

 private:
  TaskSpace space_;
  std::vector<bool> revolute_;
  int nnu_;
  double w_ = 0;
};

}  // namespace vmsim
