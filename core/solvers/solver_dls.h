// Damped least squares (seeds 4.2), optionally weighted per DOF:
//   zeta = W^-1 J^T (J W^-1 J^T + lambda^2 I)^-1 x_dot,   W = diag(weights) (W = I unweighted).
// A large weight makes a DOF expensive (it moves less). Always finite for lambda > 0;
// Degraded when sigma_min(J) < singular_threshold. With damping_region eps > 0 the damping
// varies (Nakamura & Hanafusa 1986; Chiaverini 1997): lambda^2 = damping^2 (1 - (sigma_min /
// eps)^2) below eps, 0 above it (then the solve is the exact pseudo-inverse J^T (J J^T)^-1),
// sigma_min of J W^-1/2 (of J unweighted). Unweighted with m = 6, 3 or 2 rows (m <= n),
// the M x M matrices live on the stack (fixed-size Gram G = J J^T, its damped Cholesky factor).
// The status comes from the Cholesky certificate sigma_min >= singular_threshold
// (core/solvers/singular_values.h; the singular values are computed only where it cannot
// decide): the eigenproblem would cost more than the rest of the solve.
#pragma once

#include <Eigen/Cholesky>

#include "core/solvers/singular_values.h"
#include "core/solvers/solver.h"

namespace vmsim {

class DlsSolver final : public VelocitySolver {
 public:
  // weighted: wdls; options.weights then has n entries > 0 (or none: W = I).
  DlsSolver(const SolverOptions& o, bool weighted) : options_(o), weighted_(weighted && o.weights.size() != 0) {}
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;

 private:
  template <int M>
  void solveFixed(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out);
  // Ok / Degraded from sigma_min(J) (certainly_ok: the certificate decided), Failed when the
  // damped factor failed.
  SolveStatus status(const Eigen::MatrixXd& J, bool certainly_ok, bool factored);
  // lambda^2 for B's sigma_min (variable damping, damping_region > 0), damping^2 otherwise;
  // well_inside: the certificate said sigma_min >= damping_region (no values needed).
  double dampingSquared(const Eigen::MatrixXd& B, bool well_inside);

  SolverOptions options_;
  bool weighted_;
  SingularValues singular_values_;  // of J, where the certificate cannot decide the status
  Eigen::VectorXd values_;
  Eigen::VectorXd w_inv_;
  Eigen::MatrixXd j_w_inv_;   // J W^-1, m x n
  Eigen::MatrixXd j_w_half_;  // J W^-1/2, m x n (variable damping, weighted)
  Eigen::MatrixXd a_;         // J W^-1 J^T + lambda^2 I, m x m
  Eigen::VectorXd y_;         // a^-1 x_dot, m
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace vmsim
