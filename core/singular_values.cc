#include "core/singular_values.h"

#include <cmath>

namespace vmsim {
namespace {

// The ascending eigenvalues of the k x k Gram matrix of J into *lambda; false if the solver
// failed. K > 0: fixed-size (the common 6 / 3 / 2-row tasks, unrolled, no heap); K = 0: any k.
// G = J J^T (m <= n) or J^T J (m > n), k x k.
template <typename Gram>
void formGram(const Eigen::MatrixXd& J, Gram* G) {
  if (J.rows() <= J.cols()) G->noalias() = J * J.transpose();
  else G->noalias() = J.transpose() * J;
}

template <int K>
bool gramEigenvalues(const Eigen::MatrixXd& J, Eigen::MatrixXd* gram_buffer,
                     Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>* dynamic_solver, Eigen::VectorXd* lambda) {
  if constexpr (K > 0) {
    Eigen::Matrix<double, K, K> G;
    formGram(J, &G);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, K, K>> eig(G, Eigen::EigenvaluesOnly);
    *lambda = eig.eigenvalues();
    return eig.info() == Eigen::Success;
  } else {
    formGram(J, gram_buffer);
    dynamic_solver->compute(*gram_buffer, Eigen::EigenvaluesOnly);
    *lambda = dynamic_solver->eigenvalues();
    return dynamic_solver->info() == Eigen::Success;
  }
}

}  // namespace

void SingularValues::compute(const Eigen::MatrixXd& J, Eigen::VectorXd* out) {
  const Eigen::Index k = std::min(J.rows(), J.cols());
  out->resize(k);
  exact_ = false;
  if (k == 0) return;
  bool ok = false;
  switch (k) {
    case 6: ok = gramEigenvalues<6>(J, &gram_, &eig_, &lambda_); break;
    case 3: ok = gramEigenvalues<3>(J, &gram_, &eig_, &lambda_); break;
    case 2: ok = gramEigenvalues<2>(J, &gram_, &eig_, &lambda_); break;
    default: ok = gramEigenvalues<0>(J, &gram_, &eig_, &lambda_); break;
  }
  const double lambda_max = lambda_[k - 1];
  const double limit = 1.0 / (kGramConditionLimit * kGramConditionLimit);
  // lambda_min / lambda_max = (sigma_k / sigma_1)^2; a NaN fails the comparison: exact path
  if (ok && lambda_max > 0 && lambda_[0] > limit * lambda_max) {
    for (Eigen::Index i = 0; i < k; ++i) (*out)[i] = std::sqrt(lambda_[k - 1 - i]);
    return;
  }
  exact_ = true;
  svd_.compute(J);
  *out = svd_.singularValues();
}

}  // namespace vmsim
