// The singular values of a Jacobian J (m x n) for the logged measures (sigma_min,
// manipulability, condition) and the solvers' Degraded/Failed status, without a full SVD on
// every tick. With k = min(m, n) and G the k x k Gram matrix (J J^T for m <= n, else J^T J):
//   sigma_i = sqrt(lambda_i(G)),  descending,
// one small symmetric eigenproblem (Householder tridiagonalisation + QR) instead of a Jacobi
// SVD of J. The eigenvalues of G carry an absolute error of about eps sigma_1^2, so sigma_i has
// a relative error of about eps (sigma_1 / sigma_i)^2: below a condition number of
// kGramConditionLimit (1e3) that is ~1e-10 relative at worst (tests: ~1e-13 on arm poses);
// above it, near a singularity where sigma_min decides Degraded/Failed, the values come from
// an exact JacobiSVD of J as before. Buffers are reused: after the first compute of a size,
// compute() does not allocate (tests/no_alloc).
// Where only "is sigma_min >= s?" matters (a solver's status, the run's smallest sigma_min),
// certainlyAtLeast() answers it without the eigenproblem: one Cholesky factorisation of
// G - (s (1 + kCertificateMargin))^2 I. A `true` is certain, and then the values compute()
// would give have sigma_min >= s as well; `false` means "not certain": compute the values.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace vmsim {

class SingularValues {
 public:
  // Above this condition number sigma_1 / sigma_k the exact SVD is used.
  static constexpr double kGramConditionLimit = 1e3;

  // Computes the singular values of J into *out (size min(m, n), descending).
  void compute(const Eigen::MatrixXd& J, Eigen::VectorXd* out);
  // The same from the Gram matrix G (J J^T for m <= n, else J^T J) that the caller has
  // already formed, K = min(m, n) in {6, 3, 2}; J is read only by the exact fallback.
  template <int K>
  void computeFromGram(const Eigen::MatrixXd& J, const Eigen::Matrix<double, K, K>& G, Eigen::VectorXd* out);
  // Whether sigma_min of the J with Gram matrix G (K x K, J J^T for m <= n, else J^T J) is
  // certainly >= s: G - (s (1 + kCertificateMargin))^2 I is positive definite by Cholesky.
  // Decisive only while that shift is >= kCertificateShiftFloor trace(G), far above Cholesky's
  // backward error (~5e-15 trace(G)); below it, and for a NaN G, false. s <= 0: true.
  template <int K>
  static bool certainlyAtLeast(const Eigen::Matrix<double, K, K>& G, double s);
  // The same from J itself (its Gram matrix formed here), any m x n.
  bool certainlyAtLeast(const Eigen::MatrixXd& J, double s);
  // The same from a Gram matrix G of any size the caller has formed (its buffers reused).
  bool certainlyAtLeastFromGram(const Eigen::MatrixXd& G, double s);
  static constexpr double kCertificateMargin = 1e-5;
  static constexpr double kCertificateShiftFloor = 1e-8;
  // Whether the last compute() fell back to the exact SVD (ill-conditioned or zero J).
  bool lastWasExact() const { return exact_; }

 private:
  Eigen::MatrixXd gram_;                         // k x k (k other than 6, 3, 2: those are fixed-size on the stack)
  Eigen::MatrixXd certificate_shifted_;          // G - shift I, for the dynamic-size certificate
  Eigen::LLT<Eigen::MatrixXd> certificate_llt_;  // its factor
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_;
  Eigen::VectorXd lambda_;  // k, ascending
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  bool exact_ = false;
  void finish(const Eigen::MatrixXd& J, bool ok, Eigen::VectorXd* out);  // lambda_ -> *out
};

}  // namespace vmsim
