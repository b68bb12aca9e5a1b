#include "core/solvers/singular_values.h"

#include <cmath>

namespace vmsim {
namespace {

// G = J J^T (m <= n) or J^T J (m > n), k x k.
template <typename Gram>
void formGram(const Eigen::MatrixXd& J, Gram* G) {
  if (J.rows() <= J.cols())
    G->noalias() = J * J.transpose();
  else
    G->noalias() = J.transpose() * J;
}

}  // namespace

// The ascending eigenvalues of the K x K Gram matrix (fixed size: unrolled, no heap).
template <int K>
void SingularValues::computeFromGram(const Eigen::MatrixXd& J, const Eigen::Matrix<double, K, K>& G,
                                     Eigen::VectorXd* out) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, K, K>> eig(G, Eigen::EigenvaluesOnly);
  lambda_ = eig.eigenvalues();
  out->resize(K);
  finish(J, eig.info() == Eigen::Success, out);
}

template void SingularValues::computeFromGram<6>(const Eigen::MatrixXd&, const Eigen::Matrix<double, 6, 6>&,
                                                 Eigen::VectorXd*);
template void SingularValues::computeFromGram<3>(const Eigen::MatrixXd&, const Eigen::Matrix<double, 3, 3>&,
                                                 Eigen::VectorXd*);
template void SingularValues::computeFromGram<2>(const Eigen::MatrixXd&, const Eigen::Matrix<double, 2, 2>&,
                                                 Eigen::VectorXd*);

namespace {

// Whether G - (s (1 + margin))^2 I is positive definite by Cholesky, where that shift is at or
// above the floor (else, and for a NaN G, false). `shifted` and `llt` are the caller's buffers.
// Cholesky succeeds on G - shift I: L L^T = G - shift I + E with |E| <= ~6 eps trace(G) (the
// computed factor's backward error), so lambda_min(G) >= shift - 5e-15 trace(G) >=
// shift (1 - 5e-7), i.e. sigma_min >= s (1 + 1e-5)(1 - 3e-7); the values compute() gives
// are within ~1e-10 relative of the true ones there, so they are >= s too.
template <typename Matrix, typename Factor>
bool shiftedIsPositiveDefinite(const Matrix& G, double s, Matrix* shifted, Factor* llt) {
  const double scaled = s * (1.0 + SingularValues::kCertificateMargin);
  const double shift = scaled * scaled;
  if (!(shift >= SingularValues::kCertificateShiftFloor * G.trace())) return false;
  *shifted = G;
  shifted->diagonal().array() -= shift;
  llt->compute(*shifted);
  return llt->info() == Eigen::Success;
}

}  // namespace

template <int K>
bool SingularValues::certainlyAtLeast(const Eigen::Matrix<double, K, K>& G, double s) {
  if (s <= 0) return true;  // singular values are >= 0
  Eigen::Matrix<double, K, K> shifted;
  Eigen::LLT<Eigen::Matrix<double, K, K>> llt;
  return shiftedIsPositiveDefinite(G, s, &shifted, &llt);
}

template bool SingularValues::certainlyAtLeast<6>(const Eigen::Matrix<double, 6, 6>&, double);
template bool SingularValues::certainlyAtLeast<3>(const Eigen::Matrix<double, 3, 3>&, double);
template bool SingularValues::certainlyAtLeast<2>(const Eigen::Matrix<double, 2, 2>&, double);

bool SingularValues::certainlyAtLeastFromGram(const Eigen::MatrixXd& G, double s) {
  if (s <= 0) return true;
  if (G.rows() == 0) return false;
  return shiftedIsPositiveDefinite(G, s, &certificate_shifted_, &certificate_llt_);
}

bool SingularValues::certainlyAtLeast(const Eigen::MatrixXd& J, double s) {
  if (s <= 0) return true;
  switch (std::min(J.rows(), J.cols())) {
    case 6: {
      Eigen::Matrix<double, 6, 6> G;
      formGram(J, &G);
      return certainlyAtLeast<6>(G, s);
    }
    case 3: {
      Eigen::Matrix<double, 3, 3> G;
      formGram(J, &G);
      return certainlyAtLeast<3>(G, s);
    }
    case 2: {
      Eigen::Matrix<double, 2, 2> G;
      formGram(J, &G);
      return certainlyAtLeast<2>(G, s);
    }
    default: break;
  }
  formGram(J, &gram_);
  return certainlyAtLeastFromGram(gram_, s);
}

void SingularValues::compute(const Eigen::MatrixXd& J, Eigen::VectorXd* out) {
  const Eigen::Index k = std::min(J.rows(), J.cols());
  out->resize(k);
  exact_ = false;
  if (k == 0) return;
  switch (k) {
    case 6: {
      Eigen::Matrix<double, 6, 6> G;
      formGram(J, &G);
      computeFromGram<6>(J, G, out);
      return;
    }
    case 3: {
      Eigen::Matrix<double, 3, 3> G;
      formGram(J, &G);
      computeFromGram<3>(J, G, out);
      return;
    }
    case 2: {
      Eigen::Matrix<double, 2, 2> G;
      formGram(J, &G);
      computeFromGram<2>(J, G, out);
      return;
    }
    default: break;
  }
  formGram(J, &gram_);
  eig_.compute(gram_, Eigen::EigenvaluesOnly);
  lambda_ = eig_.eigenvalues();
  finish(J, eig_.info() == Eigen::Success, out);
}

void SingularValues::finish(const Eigen::MatrixXd& J, bool ok, Eigen::VectorXd* out) {
  const Eigen::Index k = out->size();
  exact_ = false;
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
