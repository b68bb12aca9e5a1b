// Direction-preserving velocity limits: if any |zeta_i| > limit_i, the whole vector is
// scaled by s = min_i(limit_i / |zeta_i|) < 1, so its direction is kept.
#pragma once

#include <Eigen/Core>

namespace vmsim {

// Scales zeta in place; returns the scale factor applied (1 when within limits).
// limits: size of zeta, > 0, +inf for unlimited; empty = no limits.
double scaleToVelocityLimits(const Eigen::VectorXd& limits, Eigen::VectorXd* zeta);

}  // namespace vmsim
