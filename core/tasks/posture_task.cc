#include "core/tasks/posture_task.h"

#include <stdexcept>

namespace vmsim {

PostureTask::PostureTask(const TaskModel& model, const Eigen::VectorXd& q_d, const Eigen::VectorXd& gain)
    : Task("posture", model.narm(), model.nzeta, gain, "posture gain"), q_d_(q_d) {
  if (q_d.size() != model.narm()) {
    throw std::invalid_argument("posture: q has " + std::to_string(q_d.size()) + " values for " +
                                std::to_string(model.narm()) + " arm joints");
  }
  jacobian_.rightCols(model.narm()).setIdentity();
}

void PostureTask::update(const TaskInputs& in) { error_ = q_d_ - *in.q_arm; }

}  // namespace vmsim
