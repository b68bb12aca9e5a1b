#include "core/solvers/solver_transpose.h"

namespace vmsim {

void TransposeSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  singular_values_.compute(J, &values_);
  // zeta = alpha J^T x_dot
  out->zeta.noalias() = options_.transpose_gain * (J.transpose() * x_dot);
  const double sigma_min = values_.size() ? values_.minCoeff() : 0.0;
  out->status = sigma_min < options_.singular_threshold ? SolveStatus::Degraded : SolveStatus::Ok;
}

}  // namespace vmsim
