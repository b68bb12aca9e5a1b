#include "core/solvers/solver_dls.h"

#include "core/solvers/in_order_products.h"

#include <stdexcept>
#include <string>

namespace vmsim {

// G = J J^T once: the status from a Cholesky certificate on it (the singular values from its
// eigenvalues only where sigma_min may be below singular_threshold), the solve from its
// damped Cholesky factor, all M x M on the stack.
template <int M>
void DlsSolver::solveFixed(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  Eigen::Matrix<double, M, M> G;
  if constexpr (M <= 3) gramInOrder(J, &G);  // J J^T in the product's own order (core/solvers/in_order_products.h)
  else G.noalias() = J * J.transpose();
  out->has_singular_values = !SingularValues::certainlyAtLeast<M>(G, options_.singular_threshold);
  if (out->has_singular_values) singular_values_.computeFromGram<M>(J, G, &out->singular_values);
  const double lambda = options_.damping;
  G.diagonal().array() += lambda * lambda;  // a = J J^T + lambda^2 I
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(G);
  Eigen::Matrix<double, M, 1> y = x_dot;  // a^-1 x_dot
  llt.solveInPlace(y);
  out->zeta.noalias() = J.transpose() * y;
  if (!out->zeta.allFinite()) out->zeta.setZero(J.cols());
  setStatus(llt.info() == Eigen::Success, out);
}

void DlsSolver::setStatus(bool factored, SolveResult* out) const {
  if (!out->has_singular_values) {  // sigma_min certainly >= singular_threshold
    out->status = factored ? SolveStatus::Ok : SolveStatus::Failed;
    return;
  }
  const double sigma_min = out->singular_values.size() ? out->singular_values.minCoeff() : 0.0;
  out->status = !factored ? SolveStatus::Failed
                : sigma_min < options_.singular_threshold ? SolveStatus::Degraded
                                                          : SolveStatus::Ok;
}

void DlsSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  const Eigen::Index n = J.cols();
  const bool weights = weighted_ && options_.weights.size() != 0;
  if (!weights && J.rows() <= n) {
    switch (J.rows()) {
      case 6: solveFixed<6>(J, x_dot, out); return;
      case 3: solveFixed<3>(J, x_dot, out); return;
      case 2: solveFixed<2>(J, x_dot, out); return;
      default: break;
    }
  }
  if (weights) {
    if (options_.weights.size() != n) {
      throw std::invalid_argument("wdls: " + std::to_string(options_.weights.size()) +
                                  " weights given for " + std::to_string(n) + " DOFs");
    }
    w_inv_ = options_.weights.cwiseInverse();
    j_w_inv_.noalias() = J * w_inv_.asDiagonal();
  }
  const Eigen::MatrixXd& j_w_inv = weights ? j_w_inv_ : J;  // J W^-1 (W = I: J itself)
  // J W^-1 J^T; unweighted: J J^T, the Gram matrix for m <= n (as a loop up to
  // kInOrderGramRows rows, in the product's own order: core/solvers/in_order_products.h)
  if (!weights && J.rows() <= kInOrderGramRows) gramInOrder(J, &a_);
  else a_.noalias() = j_w_inv * J.transpose();
  // the status: certain without the values where nobody reads them (else they are computed)
  if (values_read_) out->has_singular_values = true;
  else if (!weights && J.rows() <= n) out->has_singular_values = !singular_values_.certainlyAtLeastFromGram(a_, options_.singular_threshold);
  else out->has_singular_values = !singular_values_.certainlyAtLeast(J, options_.singular_threshold);
  if (out->has_singular_values) singular_values_.compute(J, &out->singular_values);
  const double lambda = options_.damping;
  // a = J W^-1 J^T + lambda^2 I
  a_.diagonal().array() += lambda * lambda;
  llt_.compute(a_);
  // zeta = W^-1 J^T a^-1 x_dot; a^-1 x_dot solved in place (llt_.solve(x_dot) inside the
  // product would be a heap temporary every tick; the arithmetic is the same)
  y_ = x_dot;
  llt_.solveInPlace(y_);
  out->zeta.noalias() = j_w_inv.transpose() * y_;
  if (!out->zeta.allFinite()) out->zeta.setZero(n);
  setStatus(llt_.info() == Eigen::Success, out);
}

}  // namespace vmsim
