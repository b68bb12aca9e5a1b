#include "core/control/resolved_rate.h"

#include "core/expects.h"

namespace vmsim {

void ResolvedRateLaw::commandedTaskVelocity(const Eigen::VectorXd& sigma_d_dot, const Eigen::VectorXd& e,
                                            Eigen::VectorXd* x_dot) const {
  VMSIM_EXPECTS(gain.size() == e.size() && sigma_d_dot.size() == e.size(),
                "resolved-rate law: gain, error and feedforward of one size");
  x_dot->setZero(e.size());
  if (feedforward || open_loop) *x_dot += sigma_d_dot;
  if (!open_loop) x_dot->array() += gain.array() * e.array();
}

}  // namespace vmsim
