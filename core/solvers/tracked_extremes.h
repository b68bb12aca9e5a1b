// The smallest and largest eigenvalues and the determinant of a symmetric positive definite
// 6 x 6 matrix G that changes a little from one call to the next (a task Jacobian's Gram
// matrix J J^T along a run), at a fraction of a full eigensolve's cost:
//   det from one Cholesky factor of G; lambda_min and lambda_max by Rayleigh quotient
//   iteration started from the previous call's eigenvectors (cubic convergence: two or three
//   6 x 6 factorisations each).
// Each result is certified, never trusted: the Rayleigh quotient mu of a unit vector v with
// residual r = G v - mu v has an eigenvalue within |r| of it, and a Cholesky factorisation of
// G - (mu - delta) I (resp. (mu + delta) I - G) that succeeds shows that no eigenvalue lies
// below (above) it, up to the factorisation's backward error (<= kBackwardError trace(G)).
// Together they bound lambda_min (lambda_max) to within kRelativeTolerance of mu. Where the
// bound cannot be shown (the iteration found another eigenvalue after two crossed, G is near
// singular or indefinite, the first call), track() returns false and the caller computes the
// values in full, then seeds the next call with seed().
#pragma once

#include <Eigen/Core>

namespace vmsim {

class TrackedExtremes {
 public:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  static constexpr double kRelativeTolerance = 1e-10;  // on each eigenvalue (5e-11 on sigma = sqrt)
  static constexpr double kBackwardError = 3.6e-15;    // Cholesky's, 16 eps, relative to trace(G)

  struct Values {
    double lambda_min = 0, lambda_max = 0;
    double sqrt_det = 0;  // sqrt(det G) = prod of the Cholesky factor's diagonal
  };

  // The certified values of G into *out; false: not certain (compute them in full and seed()).
  bool track(const Matrix6d& G, Values* out);
  // The eigenvectors of the smallest and largest eigenvalues of the last G computed in full.
  void seed(const Vector6d& v_min, const Vector6d& v_max);

 private:
  Vector6d v_min_ = Vector6d::Zero(), v_max_ = Vector6d::Zero();
  bool seeded_ = false;
};

}  // namespace vmsim
