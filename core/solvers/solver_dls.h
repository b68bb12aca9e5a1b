// Damped least squares (seeds 4.2), optionally weighted per DOF:
//   zeta = W^-1 J^T (J W^-1 J^T + lambda^2 I)^-1 x_dot,   W = diag(weights) (W = I unweighted).
// A large weight makes a DOF expensive (it moves less). Always finite for lambda > 0;
// Degraded when sigma_min < singular_threshold. Unweighted with m = 6, 3 or 2 rows (m <= n):
// one fixed-size Gram matrix G = J J^T serves the singular values and a = G + lambda^2 I.
// The status comes from a Cholesky certificate (SingularValues::certainlyAtLeast) where it
// can, the singular values of J only where sigma_min may be below singular_threshold: always
// on the 6/3/2-row path, on the others (any m, weighted) where setSingularValuesRead(false)
// said nobody reads the values beyond the status; there they are computed as before.
#pragma once

#include <Eigen/Cholesky>

#include "core/solvers/singular_values.h"
#include "core/solvers/solver.h"

namespace vmsim {

class DlsSolver final : public VelocitySolver {
 public:
  DlsSolver(const SolverOptions& o, bool weighted) : options_(o), weighted_(weighted) {}
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;
  void setSingularValuesRead(bool read) override { values_read_ = read; }

 private:
  template <int M>
  void solveFixed(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out);
  void setStatus(bool factored, SolveResult* out) const;

  SolverOptions options_;
  bool weighted_;
  bool values_read_ = true;
  SingularValues singular_values_;  // of J, for the status and the measures
  Eigen::VectorXd w_inv_;
  Eigen::MatrixXd j_w_inv_;  // J W^-1, m x n
  Eigen::MatrixXd a_;        // J W^-1 J^T + lambda^2 I, m x m
  Eigen::VectorXd y_;        // a^-1 x_dot, m
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace vmsim
