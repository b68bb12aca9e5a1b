#include "core/solvers/solver_inverse.h"

#include <Eigen/LU>

namespace vmsim {

void InverseSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  singular_values_.compute(J, &values_);
  const double sigma_min = values_.size() ? values_.minCoeff() : 0.0;
  if (J.rows() != J.cols() || sigma_min < options_.singular_threshold) {
    out->zeta.setZero(J.cols());
    out->status = SolveStatus::Failed;
    return;
  }
  // zeta = J^-1 x_dot
  lu_.compute(J);
  out->zeta = lu_.solve(x_dot);
  out->status = SolveStatus::Ok;
}

}  // namespace vmsim
