// Jacobian transpose: zeta = alpha J^T x_dot (seeds 4.2, "no inverse, no problem").
// Always finite; Degraded when sigma_min < singular_threshold (for the record only).
#pragma once

#include "core/solvers/singular_values.h"
#include "core/solvers/solver.h"

namespace vmsim {

class TransposeSolver final : public VelocitySolver {
 public:
  explicit TransposeSolver(const SolverOptions& o) : options_(o) {}
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;

 private:
  SolverOptions options_;
  SingularValues singular_values_;  // of J, for the status
  Eigen::VectorXd values_;
};

}  // namespace vmsim
