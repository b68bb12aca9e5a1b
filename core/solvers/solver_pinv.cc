#include "core/solvers/solver_pinv.h"

namespace vmsim {

void PinvSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  svd_.compute(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd_.singularValues();
  // zeta = V S^+ U^T x_dot
  ut_x_.noalias() = svd_.matrixU().transpose() * x_dot;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    ut_x_[i] = s[i] > options_.pinv_tolerance ? ut_x_[i] / s[i] : 0.0;
  }
  out->zeta.noalias() = svd_.matrixV() * ut_x_;
  const double sigma_min = s.size() ? s.minCoeff() : 0.0;
  out->status = sigma_min < options_.singular_threshold ? SolveStatus::Degraded : SolveStatus::Ok;
}

}  // namespace vmsim
