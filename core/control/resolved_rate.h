// The resolved-rate motion-control law (seeds, lecture 2, 2.2 and 4.3):
//   zeta = J#(q) (sigma_d_dot + K e),   e = sigma_d - sigma,   K = diag(gain) > 0
// With feedforward off the sigma_d_dot term is dropped; the open-loop variant drops the
// feedback term instead (q(k+1) = q(k) + J^-1 x_dot dt: it drifts).
#pragma once

#include <Eigen/Core>

namespace vmsim {

struct ResolvedRateLaw {
  Eigen::VectorXd gain;     // K diagonal (m), [1/s]
  bool feedforward = true;  // add sigma_d_dot
  bool open_loop = false;   // no feedback term: the seeds' drifting open-loop scheme

  // The commanded task velocity x_dot = sigma_d_dot + K e (m), per the switches above.
  void commandedTaskVelocity(const Eigen::VectorXd& sigma_d_dot, const Eigen::VectorXd& e,
                             Eigen::VectorXd* x_dot) const;
};

}  // namespace vmsim
