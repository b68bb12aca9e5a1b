// Posture: the arm joints toward a configuration q_d (n_arm, rad | m; default q0):
//   e = q_d - q_arm,   J = [0_{n_arm x nnu}  I_{n_arm}],   no feedforward.
// Below the ee task it uses the arm's redundancy; against the ee task it is the classic
// conflicting secondary task, which reaches the least-squares optimum of its projected problem.
#pragma once

#include "core/tasks/task.h"

namespace vmsim {

class PostureTask final : public Task {
 public:
  // q_d: n_arm entries (asserted).
  PostureTask(const TaskModel& model, const Eigen::VectorXd& q_d, const Eigen::VectorXd& gain);
  void update(const TaskInputs& in) override;

 private:
  Eigen::VectorXd q_d_;
};

}  // namespace vmsim
