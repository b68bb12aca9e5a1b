// Joint limits as an inequality (set-based) task (core/tasks/inequality_task.h): avoidance that
// keeps the other tasks where the redundancy allows. One row per arm joint: for a limited
// joint the distance to its nearer range end, d_j = q_j - lo_j (J = +e_j) or hi_j - q_j
// (J = -e_j), bound 0, margin `margin` (capped at half the range); an unlimited joint's row
// never takes part. Inside the margin the row asks the joint back out at its resolved-rate
// reference K_j (margin - d_j).
// errorNorm() = |depth| over the joints inside their margins.
#pragma once

#include "core/control/joint_ranges.h"
#include "core/tasks/inequality_task.h"

namespace vmsim {

class JointLimitsTask final : public InequalityTask {
 public:
  JointLimitsTask(const TaskModel& model, const JointRanges& ranges, double margin, const Eigen::VectorXd& gain,
                  ActivationMode mode = ActivationMode::Smooth);

 private:
  void measure(const TaskInputs& in) override;

  JointRanges ranges_;
  int nnu_;
};

}  // namespace vmsim
