#include "core/control/joint_ranges.h"

#include <cmath>
#include <limits>

namespace vmsim {

JointRanges JointRanges::unlimited(int n) {
  const double inf = std::numeric_limits<double>::infinity();
  return {Eigen::VectorXd::Constant(n, -inf), Eigen::VectorXd::Constant(n, inf)};
}

bool JointRanges::limited(int j) const { return std::isfinite(lo[j]) && std::isfinite(hi[j]); }

bool JointRanges::anyLimited() const {
  for (int j = 0; j < size(); ++j)
    if (limited(j)) return true;
  return false;
}

double JointRanges::margin(const Eigen::VectorXd& q) const {
  double m = std::numeric_limits<double>::infinity();
  for (int j = 0; j < size(); ++j) {
    if (limited(j)) m = std::min(m, std::min(q[j] - lo[j], hi[j] - q[j]));
  }
  return m;
}

}  // namespace vmsim
