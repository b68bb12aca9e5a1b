#include "core/control/velocity_limits.h"

#include "core/expects.h"

namespace vmsim {

double scaleToVelocityLimits(const Eigen::VectorXd& limits, Eigen::VectorXd* zeta) {
  if (limits.size() == 0) return 1.0;
  VMSIM_EXPECTS(limits.size() == zeta->size(), "velocity limits: one per DOF of zeta");
  double s = 1.0;
  for (Eigen::Index i = 0; i < zeta->size(); ++i) {
    const double z = std::abs((*zeta)[i]);
    if (z > limits[i]) s = std::min(s, limits[i] / z);
  }
  if (s < 1.0) *zeta *= s;
  return s;
}

}  // namespace vmsim
