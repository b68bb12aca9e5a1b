#include "core/solver_dls.h"

#include <stdexcept>
#include <string>

namespace vmsim {

void DlsSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  singular_values_.compute(J, &out->singular_values);
  const Eigen::Index n = J.cols();
  if (weighted_ && options_.weights.size() != 0) {
    if (options_.weights.size() != n) {
      throw std::invalid_argument("wdls: " + std::to_string(options_.weights.size()) +
                                  " weights given for " + std::to_string(n) + " DOFs");
    }
    w_inv_ = options_.weights.cwiseInverse();
  } else {
    w_inv_.setOnes(n);
  }
  const double lambda = options_.damping;
  // a = J W^-1 J^T + lambda^2 I
  j_w_inv_.noalias() = J * w_inv_.asDiagonal();
  a_.noalias() = j_w_inv_ * J.transpose();
  a_.diagonal().array() += lambda * lambda;
  llt_.compute(a_);
  // zeta = W^-1 J^T a^-1 x_dot; a^-1 x_dot solved in place (llt_.solve(x_dot) inside the
  // product would be a heap temporary every tick; the arithmetic is the same)
  y_ = x_dot;
  llt_.solveInPlace(y_);
  out->zeta.noalias() = j_w_inv_.transpose() * y_;
  if (!out->zeta.allFinite()) out->zeta.setZero(n);
  const double sigma_min = out->singular_values.size() ? out->singular_values.minCoeff() : 0.0;
  out->status = (llt_.info() != Eigen::Success) ? SolveStatus::Failed
                : sigma_min < options_.singular_threshold ? SolveStatus::Degraded
                                                          : SolveStatus::Ok;
}

}  // namespace vmsim
