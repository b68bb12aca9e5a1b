#include "core/control/joint_limit_guard.h"

#include <algorithm>

#include "core/expects.h"

namespace vmsim {

JointLimitGuard::JointLimitGuard(const JointRanges& r, int nnu, double braking_time, double band)
    : ranges_(r), nnu_(nnu), braking_time_(braking_time), band_(band) {
  VMSIM_EXPECTS(braking_time >= 0 && band >= 0, "joint-limit guard: braking time and band >= 0");
}

bool JointLimitGuard::apply(const Eigen::VectorXd& q, double dt, Eigen::VectorXd* zeta) const {
  VMSIM_EXPECTS(q.size() == ranges_.size() && zeta->size() == nnu_ + ranges_.size(),
                "joint-limit guard: sizes of the arm");
  const double T = dt + braking_time_;
  bool acted = false;
  for (int j = 0; j < ranges_.size(); ++j) {
    if (!ranges_.limited(j)) continue;
    // (lo + band - q) / T <= q_dot <= (hi - band - q) / T, with 0 always allowed
    const double band = std::min(band_, 0.25 * (ranges_.hi[j] - ranges_.lo[j]));
    const double v_min = std::min(0.0, (ranges_.lo[j] + band - q[j]) / T);
    const double v_max = std::max(0.0, (ranges_.hi[j] - band - q[j]) / T);
    double& v = (*zeta)[nnu_ + j];
    const double clamped = std::clamp(v, v_min, v_max);
    if (clamped != v) {
      v = clamped;
      acted = true;
    }
  }
  return acted;
}

}  // namespace vmsim
