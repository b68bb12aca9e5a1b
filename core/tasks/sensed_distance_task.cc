#include "core/tasks/sensed_distance_task.h"

#include "core/expects.h"

namespace vmsim {

SensedDistanceTask::SensedDistanceTask(std::string name, int rows, int sensor, double bound, double margin,
                                       const TaskModel& model, const Eigen::VectorXd& gain, ActivationMode mode)
    : InequalityTask(std::move(name), rows, model, gain, mode), sensor_(sensor) {
  VMSIM_EXPECTS(sensor >= 0 && rows >= 1 && margin > 0, "a sensed distance task: a sensor, rows, margin > 0");
  bound_.setConstant(bound);
  margin_.setConstant(margin);
}

void SensedDistanceTask::measure(const TaskInputs& in) {
  VMSIM_EXPECTS(in.sensed && sensor_ < static_cast<int>(in.sensed->size()), "the task's readings");
  const SensedDistances& s = (*in.sensed)[static_cast<size_t>(sensor_)];
  VMSIM_EXPECTS(s.d.size() == d_.size() && s.J.rows() == g_.rows() && s.J.cols() == g_.cols(), "readings of its size");
  d_ = s.d;
  g_ = s.J;
}

}  // namespace vmsim
