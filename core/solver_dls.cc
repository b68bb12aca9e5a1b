#include "core/solver_dls.h"

#include <stdexcept>
#include <string>

namespace vmsim {

void DlsSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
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
  // a = J W^-1 J^T + lambda^2 I. Unit weights: J W^-1 = J (x 1.0 is exact), and J J^T
  // serves the solve and the measures.
  const bool unit_weights = !(weighted_ && options_.weights.size() != 0);
  const Eigen::MatrixXd* j_w_inv = &J;
  if (unit_weights && J.rows() <= n) {
    jjt_.noalias() = J * J.transpose();
    a_ = jjt_;
    measures_.compute(J, &out->singular_values, &jjt_);
  } else {
    j_w_inv_.noalias() = J * w_inv_.asDiagonal();
    j_w_inv = &j_w_inv_;
    a_.noalias() = j_w_inv_ * J.transpose();
    measures_.compute(J, &out->singular_values);
  }
  a_.diagonal().array() += lambda * lambda;
  llt_.compute(a_);
  // zeta = W^-1 J^T a^-1 x_dot (solved in place: no temporary)
  y_ = x_dot;
  llt_.solveInPlace(y_);
  out->zeta.noalias() = j_w_inv->transpose() * y_;
  if (!out->zeta.allFinite()) out->zeta.setZero(n);
  const double sigma_min = out->singular_values.size() ? out->singular_values.minCoeff() : 0.0;
  out->status = (llt_.info() != Eigen::Success) ? SolveStatus::Failed
                : sigma_min < options_.singular_threshold ? SolveStatus::Degraded
                                                          : SolveStatus::Ok;
}

}  // namespace vmsim
