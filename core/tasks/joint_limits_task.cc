#include "core/tasks/joint_limits_task.h"

#include <cmath>

#include "core/expects.h"

namespace vmsim {

JointLimitsTask::JointLimitsTask(const TaskModel& model, const JointRanges& ranges, double margin,
                                 const Eigen::VectorXd& gain)
    : Task("joint_limits", model.narm(), model.nzeta, gain), ranges_(ranges), nnu_(model.nnu) {
  VMSIM_EXPECTS(ranges.size() == model.narm(), "joint_limits: one range per arm joint");
  VMSIM_EXPECTS(ranges.anyLimited(), "joint_limits: a limited joint");
  VMSIM_EXPECTS(margin > 0, "joint_limits: margin > 0");
  margin_.resize(ranges.size());
  for (int j = 0; j < ranges.size(); ++j) {
    margin_[j] = ranges.limited(j) ? std::min(margin, 0.5 * (ranges.hi[j] - ranges.lo[j])) : 0.0;
  }
  q_.setZero(ranges.size());
  reference_.setZero(ranges.size());
  side_.assign(static_cast<size_t>(ranges.size()), 0);
  active_.assign(static_cast<size_t>(ranges.size()), false);
  resizeRows(0);
  reserveRows(ranges.size());  // every active set size swaps in without allocating
}

void JointLimitsTask::update(const TaskInputs& in) {
  q_ = *in.q_arm;
  double depth2 = 0;
  for (int j = 0; j < ranges_.size(); ++j) {
    int s = 0;
    if (ranges_.limited(j)) {
      const double lower = ranges_.lo[j] + margin_[j], upper = ranges_.hi[j] - margin_[j];
      // lower <= upper (margin capped at half the range), so the zones do not overlap
      if (q_[j] < lower)
        s = +1, reference_[j] = lower;
      else if (q_[j] > upper)
        s = -1, reference_[j] = upper;
    }
    side_[static_cast<size_t>(j)] = s;
    if (s != 0) depth2 += (reference_[j] - q_[j]) * (reference_[j] - q_[j]);
  }
  depth_norm_ = std::sqrt(depth2);
  fillRows();
}

bool JointLimitsTask::violates(int j, double q_dot) const {
  const double bound = gain_full_[j] * (reference_[j] - q_[j]);  // the reference velocity out of the zone
  return side(j) > 0 ? q_dot < bound : side(j) < 0 ? q_dot > bound : false;
}

void JointLimitsTask::deactivateAll() {
  active_.assign(active_.size(), false);
  fillRows();
}

bool JointLimitsTask::addViolated(const Eigen::VectorXd& zeta) {
  bool changed = false;
  for (int j = 0; j < ranges_.size(); ++j) {
    const size_t k = static_cast<size_t>(j);
    if (!active_[k] && violates(j, zeta[nnu_ + j])) active_[k] = changed = true;
  }
  if (changed) fillRows();
  return changed;
}

bool JointLimitsTask::activate(const Eigen::VectorXd& zeta_free) {
  const bool had_any = dimension() > 0;
  if (had_any) deactivateAll();
  return addViolated(zeta_free) || had_any;
}

bool JointLimitsTask::grow(const Eigen::VectorXd& zeta) { return addViolated(zeta); }

void JointLimitsTask::fillRows() {
  int m = 0;
  for (bool a : active_) m += a ? 1 : 0;
  resizeRows(m);
  jacobian_.setZero();
  int r = 0;
  for (int j = 0; j < ranges_.size(); ++j) {
    if (!active_[static_cast<size_t>(j)]) continue;
    // e_j = zone boundary - q_j;  J = unit row of joint j;  x_j = K_j e_j
    error_[r] = reference_[j] - q_[j];
    law_.gain[r] = gain_full_[j];
    jacobian_(r, nnu_ + j) = 1.0;
    ++r;
  }
}

}  // namespace vmsim
