// Inverse solver: zeta = J^-1 x_dot, for a square, full-rank J (seeds 4.2).
// Failed (zeta = 0) when J is not square or sigma_min < singular_threshold.
#pragma once

#include <Eigen/LU>

#include "core/solvers/singular_values.h"
#include "core/solvers/solver.h"

namespace vmsim {

class InverseSolver final : public VelocitySolver {
 public:
  explicit InverseSolver(const SolverOptions& o) : options_(o) {}
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;

 private:
  SolverOptions options_;
  SingularValues singular_values_;  // of J, for the status
  Eigen::VectorXd values_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace vmsim
