// The singular values of a Jacobian J (m x n), cheaply: the square roots of the eigenvalues
// of its Gram matrix G = J J^T (m <= n) or J^T J (m > n), k x k, k = min(m, n) <= 6, by
// Householder tridiagonalization and implicit symmetric QR steps with Wilkinson shifts
// (Golub & Van Loan, Matrix Computations, 8.3), eigenvalues only. Descending, like
// JacobiSVD's. About 10x cheaper than Eigen's JacobiSVD (and 4x than its SelfAdjointEigenSolver)
// for a 6 x 6 J, since the sizes are tiny and fixed.
// Accuracy: an eigenvalue of G is exact to ~eps sigma_max^2, so sigma_i to ~eps (sigma_max /
// sigma_i)^2 relative. Where that is not good enough, near a singularity (sigma_min <
// 1e-2 sigma_max: relative error bound 2e-12), and for k > 6, it falls back to the exact
// JacobiSVD of J, so sigma_min stays accurate down to ~eps sigma_max.
// For the measures (sigma_min, manipulability, condition) and the Degraded threshold; the
// solves need no singular values (dls, transpose) or keep their own SVD (pinv, inverse).
// Sized on the first call; later calls of the same size do not allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>

namespace vmsim {

class GramSingularValues {
 public:
  // s: resized to min(m, n). `gram_jjt`, when given, is J J^T already computed (m <= n).
  void compute(const Eigen::MatrixXd& J, Eigen::VectorXd* s, const Eigen::MatrixXd* gram_jjt = nullptr);

  // The eigenvalues of a symmetric k x k matrix (k <= 6, lower triangle read), ascending.
  static void symmetricEigenvalues(const double* a_colmajor, int k, double* eigenvalues);

  // Singular-value ratio below which the exact SVD is used instead.
  static constexpr double kSvdBelowRatio = 1e-2;

 private:
  Eigen::MatrixXd gram_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
};

}  // namespace vmsim
