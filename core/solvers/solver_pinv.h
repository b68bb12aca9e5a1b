// Moore-Penrose pseudo-inverse by SVD: zeta = V S^+ U^T x_dot, with singular values below
// pinv_tolerance dropped (seeds 4.2). Degraded when sigma_min < singular_threshold.
#pragma once

#include <Eigen/SVD>

#include "core/solvers/solver.h"

namespace vmsim {

class PinvSolver final : public VelocitySolver {
 public:
  explicit PinvSolver(const SolverOptions& o) : options_(o) {}
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;

 private:
  SolverOptions options_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd ut_x_;
};

}  // namespace vmsim
