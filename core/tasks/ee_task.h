// The end-effector task of the seeds (lecture 2): sigma = the task-space part of the ee
// frame (core/kinematics/task_space.h: position 3, pose 6, planar 2), e = sigma_d - sigma,
// J = the task rows of the 6 x n twist Jacobian, feedforward = the target's task velocity.
// Alone in a stack this is today's resolved-rate controller: zeta = J# (sigma_d_dot + K e).
#pragma once

#include "core/tasks/task.h"

namespace vmsim {

struct EeTaskSettings {
  TaskSpace space = TaskSpace::Position;
  Eigen::VectorXd gain = Eigen::VectorXd::Constant(1, 2.0);  // size 1 or m [1/s]
  bool feedforward = true;
  bool open_loop = false;  // the seeds' drifting scheme: no feedback term
};

class EeTask final : public Task {
 public:
  EeTask(const EeTaskSettings& settings, int nzeta);
  void update(const TaskInputs& in) override;
  TaskSpace space() const { return space_; }
  double positionError() const { return pos_err_; }     // |p_d - p| [m] (planar: |e|)
  double orientationError() const { return ori_err_; }  // |rotvec(R_d R^T)| [rad] (pose)

 private:
  TaskSpace space_;
  double pos_err_ = 0, ori_err_ = 0;
};

}  // namespace vmsim
