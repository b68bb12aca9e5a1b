#include "core/tasks/joint_limits_task.h"

#include <algorithm>

#include "core/expects.h"

namespace vmsim {

JointLimitsTask::JointLimitsTask(const TaskModel& model, const JointRanges& ranges, double margin,
                                 const Eigen::VectorXd& gain, ActivationMode mode)
    : InequalityTask("joint_limits", model.narm(), model, gain, mode), ranges_(ranges), nnu_(model.nnu) {
  VMSIM_EXPECTS(ranges.size() == model.narm(), "joint_limits: one range per arm joint");
  VMSIM_EXPECTS(ranges.anyLimited(), "joint_limits: a limited joint");
  VMSIM_EXPECTS(margin > 0, "joint_limits: margin > 0");
  for (int j = 0; j < ranges.size(); ++j) {
    margin_[j] = ranges.limited(j) ? std::min(margin, 0.5 * (ranges.hi[j] - ranges.lo[j])) : 1.0;
  }
}

void JointLimitsTask::measure(const TaskInputs& in) {
  const Eigen::VectorXd& q = *in.q_arm;
  for (int j = 0; j < ranges_.size(); ++j) {
    g_(j, nnu_ + j) = 0;
    if (!ranges_.limited(j)) {
      d_[j] = 1e300;  // never inside a margin
      continue;
    }
    const bool lower = q[j] - ranges_.lo[j] <= ranges_.hi[j] - q[j];  // the nearer end
    d_[j] = lower ? q[j] - ranges_.lo[j] : ranges_.hi[j] - q[j];
    g_(j, nnu_ + j) = lower ? 1.0 : -1.0;
  }
}

}  // namespace vmsim
