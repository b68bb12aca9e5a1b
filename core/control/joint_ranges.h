// The position ranges of the controlled arm joints (rad for hinges, m for slides), as plain
// numbers: read from the model's limited joints (sim/plant.h) or a DH table's `range`.
// Unlimited joints have lo = -inf, hi = +inf.
#pragma once

#include <Eigen/Core>

namespace vmsim {

struct JointRanges {
  Eigen::VectorXd lo, hi;  // n_arm each

  static JointRanges unlimited(int n_arm);
  int size() const { return static_cast<int>(lo.size()); }
  bool limited(int j) const;  // a finite range
  bool anyLimited() const;
  // The closest approach to a range end over the limited joints: min_j min(q_j - lo_j,
  // hi_j - q_j) (negative when a joint is outside); +inf when no joint is limited.
  double margin(const Eigen::VectorXd& q_arm) const;
};

}  // namespace vmsim
