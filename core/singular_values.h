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
#pragma once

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
  // Whether the last compute() fell back to the exact SVD (ill-conditioned or zero J).
  bool lastWasExact() const { return exact_; }

 private:
  Eigen::MatrixXd gram_;  // k x k (k other than 6, 3, 2: those are fixed-size on the stack)
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_;
  Eigen::VectorXd lambda_;  // k, ascending
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  bool exact_ = false;
  void finish(const Eigen::MatrixXd& J, bool ok, Eigen::VectorXd* out);  // lambda_ -> *out
};

}  // namespace vmsim
