// Damped least squares (seeds 4.2), optionally weighted per DOF:
//   zeta = W^-1 J^T (J W^-1 J^T + lambda^2 I)^-1 x_dot,   W = diag(weights) (W = I unweighted).
// A large weight makes a DOF expensive (it moves less). Always finite for lambda > 0;
// Degraded when sigma_min < singular_threshold. The singular values (for the measures and
// that threshold) come from the eigenvalues of J J^T (core/gram_singular_values.h).
#pragma once

#include <Eigen/Cholesky>

#include "core/gram_singular_values.h"
#include "core/solver.h"

namespace vmsim {

class DlsSolver final : public VelocitySolver {
 public:
  DlsSolver(const SolverOptions& o, bool weighted) : options_(o), weighted_(weighted) {}
  const char* name() const override { return weighted_ ? "wdls" : "dls"; }
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;

 private:
  SolverOptions options_;
  bool weighted_;
  GramSingularValues measures_;  // the singular values (measures only; the solve needs none)
  Eigen::VectorXd w_inv_;
  Eigen::MatrixXd j_w_inv_;  // J W^-1, m x n
  Eigen::MatrixXd jjt_;      // J J^T, m x m
  Eigen::MatrixXd a_;        // J W^-1 J^T + lambda^2 I, m x m
  Eigen::VectorXd y_;        // a^-1 x_dot, m
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace vmsim
