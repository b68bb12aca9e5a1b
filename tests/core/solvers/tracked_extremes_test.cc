#include "core/solvers/tracked_extremes.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/solvers/jacobian_measures.h"

namespace vmsim {
namespace {

using Matrix6d = TrackedExtremes::Matrix6d;
using Vector6d = TrackedExtremes::Vector6d;

// Seeds `t` with the exact extreme eigenvectors of G.
void seedFrom(const Matrix6d& G, TrackedExtremes* t) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(G);
  t->seed(eig.eigenvectors().col(0), eig.eigenvectors().col(5));
}

// A 6 x 7 Jacobian moving smoothly with s (a pose task's J along a path).
Eigen::MatrixXd movingJacobian(double s) {
  Eigen::MatrixXd J(6, 7);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 7; ++c) J(r, c) = std::sin(1.3 * r + 0.7 * c + s * (0.5 + 0.1 * r)) + (r == c ? 1.5 : 0.0);
  }
  return J;
}

TEST(TrackedExtremes, AgreeWithTheFullEigensolveAlongAPathAndMostlyWithoutIt) {
  TrackedExtremes t;
  int tracked = 0, calls = 0;
  for (double s = 0; s < 3.0; s += 0.01, ++calls) {
    const Eigen::MatrixXd J = movingJacobian(s);
    const Matrix6d G = J * J.transpose();
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(G);
    TrackedExtremes::Values v;
    if (!t.track(G, &v)) {
      seedFrom(G, &t);
      continue;
    }
    ++tracked;
    const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[5];
    EXPECT_NEAR(v.lambda_min, lo, 1e-10 * lo) << "s = " << s;
    EXPECT_NEAR(v.lambda_max, hi, 1e-10 * hi) << "s = " << s;
    const double sqrt_det = std::sqrt(G.determinant());
    EXPECT_NEAR(v.sqrt_det, sqrt_det, 1e-10 * sqrt_det) << "s = " << s;
  }
  EXPECT_GE(tracked, calls - 3);  // the first call seeds; the path has no crossing of the extremes
}

// After the smallest eigenvalues cross, the iteration from the old vector converges to an
// eigenvalue that is no longer the smallest (here exactly, with a zero residual): the
// certificate must refuse it.
TEST(TrackedExtremes, RefuseAnEigenvalueThatIsNoLongerTheExtreme) {
  TrackedExtremes t;
  const Matrix6d before = Vector6d(1, 2, 3, 4, 5, 6).asDiagonal();
  seedFrom(before, &t);
  TrackedExtremes::Values v;
  ASSERT_TRUE(t.track(before, &v));
  EXPECT_DOUBLE_EQ(v.lambda_min, 1.0);
  const Matrix6d min_crossed = Vector6d(3, 2, 1, 4, 5, 6).asDiagonal();
  EXPECT_FALSE(t.track(min_crossed, &v)) << "lambda_min " << v.lambda_min;
  seedFrom(before, &t);
  const Matrix6d max_crossed = Vector6d(1, 2, 3, 4, 7, 5).asDiagonal();
  EXPECT_FALSE(t.track(max_crossed, &v)) << "lambda_max " << v.lambda_max;
}

TEST(TrackedExtremes, RefuseNearSingularIndefiniteAndUnseeded) {
  TrackedExtremes t;
  const Matrix6d G = Vector6d(1e-9, 2, 3, 4, 5, 6).asDiagonal();
  TrackedExtremes::Values v;
  EXPECT_FALSE(t.track(G, &v));  // not seeded
  seedFrom(G, &t);
  EXPECT_FALSE(t.track(G, &v));  // the Cholesky error bound exceeds the tolerance at lambda_min
  const Matrix6d indefinite = Vector6d(-1, 2, 3, 4, 5, 6).asDiagonal();
  seedFrom(indefinite, &t);
  EXPECT_FALSE(t.track(indefinite, &v));
}

// The measurer along a path gives what the full SVD gives, call after call.
TEST(TrackedExtremes, MeasurerAgreesWithTheSvdAlongAPath) {
  JacobianMeasurer measurer;
  for (double s = 0; s < 2.0; s += 0.02) {
    const Eigen::MatrixXd J = movingJacobian(s);
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
    const JacobianMeasures m = measurer.of(J);
    EXPECT_NEAR(m.sigma_min, sv[5], 1e-10 * sv[5]);
    EXPECT_NEAR(m.condition, sv[0] / sv[5], 1e-10 * sv[0] / sv[5]);
    EXPECT_NEAR(m.manipulability, sv.prod(), 1e-10 * sv.prod());
  }
}

}  // namespace
}  // namespace vmsim
