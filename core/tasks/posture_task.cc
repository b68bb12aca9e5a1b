#include "core/tasks/posture_task.h"

#include "core/expects.h"

namespace vmsim {

PostureTask::PostureTask(const TaskModel& model, const Eigen::VectorXd& q_d, const Eigen::VectorXd& gain)
    : Task("posture", model.narm(), model.nzeta, gain), q_d_(q_d) {
  VMSIM_EXPECTS(q_d.size() == model.narm(), "posture: one position per arm joint");
  jacobian_.rightCols(model.narm()).setIdentity();
}

void PostureTask::update(const TaskInputs& in) { error_ = q_d_ - *in.q_arm; }

}  // namespace vmsim
