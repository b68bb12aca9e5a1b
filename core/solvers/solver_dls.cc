#include "core/solvers/solver_dls.h"

#include "core/expects.h"
#include "core/solvers/small_products.h"

namespace vmsim {

// G = J J^T once: the status from the certificate on it, the solve from its damped Cholesky
// factor, all M x M on the stack.
template <int M>
void DlsSolver::solveFixed(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  Eigen::Matrix<double, M, M> G;
  gramOfRows(J, &G);  // J J^T
  const bool certainly_ok = SingularValues::certainlyAtLeast<M>(G, options_.singular_threshold);
  const bool well_inside =
      options_.damping_region > 0 && SingularValues::certainlyAtLeast<M>(G, options_.damping_region);
  G.diagonal().array() += dampingSquared(J, well_inside);  // a = J J^T + lambda^2 I
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(G);
  Eigen::Matrix<double, M, 1> y = x_dot;  // a^-1 x_dot
  llt.solveInPlace(y);
  out->zeta.noalias() = J.transpose() * y;
  if (!out->zeta.allFinite()) out->zeta.setZero(J.cols());
  out->status = status(J, certainly_ok, llt.info() == Eigen::Success);
}

double DlsSolver::dampingSquared(const Eigen::MatrixXd& B, bool well_inside) {
  const double d2 = options_.damping * options_.damping;
  const double region = options_.damping_region;
  if (region <= 0) return d2;  // fixed damping
  if (well_inside) return 0;   // sigma_min >= region: the pseudo-inverse itself
  singular_values_.compute(B, &values_);
  const double s = values_.size() ? values_.minCoeff() : 0.0;
  return s < region ? d2 * (1 - (s / region) * (s / region)) : 0.0;
}

SolveStatus DlsSolver::status(const Eigen::MatrixXd& J, bool certainly_ok, bool factored) {
  if (!factored) return SolveStatus::Failed;
  if (certainly_ok) return SolveStatus::Ok;
  singular_values_.compute(J, &values_);
  const double sigma_min = values_.size() ? values_.minCoeff() : 0.0;
  return sigma_min < options_.singular_threshold ? SolveStatus::Degraded : SolveStatus::Ok;
}

void DlsSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  const Eigen::Index n = J.cols();
  if (!weighted_ && J.rows() <= n) {
    switch (J.rows()) {
      case 6: solveFixed<6>(J, x_dot, out); return;
      case 3: solveFixed<3>(J, x_dot, out); return;
      case 2: solveFixed<2>(J, x_dot, out); return;
      default: break;
    }
  }
  if (weighted_) {
    VMSIM_EXPECTS(options_.weights.size() == n, "wdls: one weight per DOF");
    w_inv_ = options_.weights.cwiseInverse();
    j_w_inv_.noalias() = J * w_inv_.asDiagonal();
  }
  const Eigen::MatrixXd& j_w_inv = weighted_ ? j_w_inv_ : J;  // J W^-1 (W = I: J itself)
  // J W^-1 J^T; unweighted: J J^T, the Gram matrix for m <= n
  if (weighted_)
    a_.noalias() = j_w_inv * J.transpose();
  else
    gramOfRows(J, &a_);
  // the status is about J itself: its Gram matrix is a_ where unweighted with m <= n
  const bool certainly_ok = !weighted_ && J.rows() <= n
                                ? singular_values_.certainlyAtLeastFromGram(a_, options_.singular_threshold)
                                : singular_values_.certainlyAtLeast(J, options_.singular_threshold);
  // variable damping: sigma_min of J W^-1/2, whose Gram matrix is a_ (m <= n)
  double lambda2 = options_.damping * options_.damping;
  if (options_.damping_region > 0) {
    const bool well_inside = J.rows() <= n && singular_values_.certainlyAtLeastFromGram(a_, options_.damping_region);
    if (weighted_) j_w_half_.noalias() = J * options_.weights.cwiseSqrt().cwiseInverse().asDiagonal();
    lambda2 = dampingSquared(weighted_ ? j_w_half_ : J, well_inside);
  }
  // a = J W^-1 J^T + lambda^2 I
  a_.diagonal().array() += lambda2;
  llt_.compute(a_);
  // zeta = W^-1 J^T a^-1 x_dot; a^-1 x_dot solved in place (llt_.solve(x_dot) inside the
  // product would be a heap temporary every tick; the arithmetic is the same)
  y_ = x_dot;
  llt_.solveInPlace(y_);
  out->zeta.noalias() = j_w_inv.transpose() * y_;
  if (!out->zeta.allFinite()) out->zeta.setZero(n);
  out->status = status(J, certainly_ok, llt_.info() == Eigen::Success);
}

}  // namespace vmsim
