#include "core/singular_values.h"

#include <cmath>

namespace vmsim {

void SingularValues::compute(const Eigen::MatrixXd& J, Eigen::VectorXd* out) {
  const Eigen::Index k = std::min(J.rows(), J.cols());
  out->resize(k);
  exact_ = false;
  if (k == 0) return;
  // G = J J^T (m <= n) or J^T J (m > n), k x k
  if (J.rows() <= J.cols()) gram_.noalias() = J * J.transpose();
  else gram_.noalias() = J.transpose() * J;
  eig_.compute(gram_, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& lambda = eig_.eigenvalues();  // ascending
  const double lambda_max = lambda[k - 1];
  const double limit = 1.0 / (kGramConditionLimit * kGramConditionLimit);
  // lambda_min / lambda_max = (sigma_k / sigma_1)^2; a NaN fails the comparison: exact path
  if (eig_.info() == Eigen::Success && lambda_max > 0 && lambda[0] > limit * lambda_max) {
    for (Eigen::Index i = 0; i < k; ++i) (*out)[i] = std::sqrt(lambda[k - 1 - i]);
    return;
  }
  exact_ = true;
  svd_.compute(J);
  *out = svd_.singularValues();
}

}  // namespace vmsim
