// Joint limits as a set-based (inequality) task: avoidance that keeps the other tasks where
// the redundancy allows. A limited arm joint j is in its activation zone within `margin` of
// a range end (margin capped at half the range); there the task asks that it moves out of
// the zone at least as fast as its resolved-rate reference,
//   lower end: q_dot_j >= K_j (lo_j + margin - q_j),   upper end: q_dot_j <= K_j (hi_j - margin - q_j).
// A row is active (an equality q_dot_j = K_j e_j, e_j = the zone boundary - q_j, J = the unit
// row of that joint in zeta) only when the command the stack gives without it breaks its
// inequality (activate), or the command with the rows chosen so far does (grow). The test is
// the inequality itself: at the switch the active row asks exactly what the free command
// gives, so the command is continuous and the active set does not chatter.
// errorNorm() = |depth| over the limited joints, depth_j = how far q_j is inside its zone.
#pragma once

#include <vector>

#include "core/control/joint_ranges.h"
#include "core/tasks/task.h"

namespace vmsim {

class JointLimitsTask final : public Task {
 public:
  JointLimitsTask(const TaskModel& model, const JointRanges& ranges, double margin, const Eigen::VectorXd& gain);
  int maxDimension() const override { return static_cast<int>(gain_full_.size()); }
  void update(const TaskInputs& in) override;
  double errorNorm() const override { return depth_norm_; }
  bool setBased() const override { return true; }
  void deactivateAll() override;
  bool activate(const Eigen::VectorXd& zeta_free) override;
  bool grow(const Eigen::VectorXd& zeta) override;
  int activeCount() const override { return dimension(); }
  bool isActive(int j) const { return active_[static_cast<size_t>(j)]; }

 private:
  // +1: in the zone at the lower end, -1: upper end, 0: outside the zones.
  int side(int j) const { return side_[static_cast<size_t>(j)]; }
  bool violates(int j, double q_dot) const;
  bool addViolated(const Eigen::VectorXd& zeta);
  void fillRows();

  JointRanges ranges_;
  Eigen::VectorXd margin_;  // n_arm, capped at half of each range
  int nnu_;
  Eigen::VectorXd q_, reference_;  // n_arm: positions and the zone boundary each aims at
  std::vector<int> side_;
  std::vector<bool> active_;
  double depth_norm_ = 0;
};

}  // namespace vmsim
