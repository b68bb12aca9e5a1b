// The Gram-matrix singular values against Eigen's JacobiSVD and SelfAdjointEigenSolver (the
// independent computations), on fixed random matrices of the task sizes the controller sees.
#include "core/gram_singular_values.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace vmsim {
namespace {

Eigen::MatrixXd randomMatrix(int m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  return A;
}

TEST(GramSingularValues, EqualJacobiSvdOnWellConditionedJacobians) {
  GramSingularValues g;
  Eigen::VectorXd s;
  int fast = 0;
  for (auto [m, n] : {std::pair{2, 2}, std::pair{3, 6}, std::pair{6, 6}, std::pair{3, 11}, std::pair{6, 11},
                      std::pair{6, 4}, std::pair{2, 7}}) {
    for (unsigned seed = 1; seed <= 50; ++seed) {
      const Eigen::MatrixXd J = randomMatrix(m, n, seed * 100 + static_cast<unsigned>(m * 10 + n));
      const Eigen::VectorXd ref = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
      g.compute(J, &s);
      ASSERT_EQ(s.size(), ref.size());
      if (ref.minCoeff() >= GramSingularValues::kSvdBelowRatio * ref.maxCoeff()) ++fast;
      for (Eigen::Index i = 0; i < ref.size(); ++i) {
        // eps (sigma_max / sigma_i)^2 relative, at most 2e-12 on the fast path
        EXPECT_NEAR(s[i], ref[i], 2e-12 * ref[i]) << m << "x" << n << " seed " << seed << " i " << i;
      }
    }
  }
  EXPECT_GT(fast, 250);  // most random Jacobians take the fast path (else it is not tested)
}

TEST(GramSingularValues, NearASingularityEqualsTheSvdExactly) {
  // sigma_min / sigma_max < 1e-2: the SVD's values, to the last bit.
  Eigen::MatrixXd J = randomMatrix(6, 6, 7);
  J.col(5) = J.col(4) + 1e-4 * J.col(3);
  const Eigen::VectorXd ref = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  ASSERT_LT(ref.minCoeff(), 1e-3 * ref.maxCoeff());
  GramSingularValues g;
  Eigen::VectorXd s;
  g.compute(J, &s);
  for (Eigen::Index i = 0; i < ref.size(); ++i) EXPECT_EQ(s[i], ref[i]) << i;
}

TEST(GramSingularValues, RankDeficientJacobianHasZeroSigmaMin) {
  Eigen::MatrixXd J = randomMatrix(3, 6, 9);
  J.row(2) = 2.0 * J.row(0) - J.row(1);  // rank 2
  GramSingularValues g;
  Eigen::VectorXd s;
  g.compute(J, &s);
  EXPECT_NEAR(s[2], 0.0, 1e-14 * s[0]);
  EXPECT_GE(s[2], 0.0);
}

TEST(GramSingularValues, GivenJJtIsUsed) {
  const Eigen::MatrixXd J = randomMatrix(6, 6, 11);
  const Eigen::MatrixXd jjt = 4.0 * J * J.transpose();  // the singular values of 2 J
  GramSingularValues g;
  Eigen::VectorXd s;
  g.compute(J, &s, &jjt);
  const Eigen::VectorXd ref = Eigen::JacobiSVD<Eigen::MatrixXd>(2.0 * J).singularValues();
  for (Eigen::Index i = 0; i < ref.size(); ++i) EXPECT_NEAR(s[i], ref[i], 1e-12 * ref[i]);
}

TEST(GramSingularValues, SymmetricEigenvaluesEqualSelfAdjointEigenSolver) {
  for (int k = 1; k <= 6; ++k) {
    for (unsigned seed = 1; seed <= 40; ++seed) {
      const Eigen::MatrixXd A = randomMatrix(k, k, seed * 7 + static_cast<unsigned>(k));
      Eigen::MatrixXd S = A + A.transpose();  // indefinite
      if (seed % 4 == 0) S = Eigen::MatrixXd(Eigen::VectorXd::LinSpaced(k, 1, k).asDiagonal());  // already diagonal
      if (seed % 4 == 1 && k >= 3) {  // a repeated eigenvalue: Q diag(1, 1, 3, ...) Q^T
        const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
        Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(k, 1, k);
        d[1] = d[0];
        S = Q * d.asDiagonal() * Q.transpose();
      }
      const Eigen::VectorXd ref = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues();
      double ev[6];
      GramSingularValues::symmetricEigenvalues(S.data(), k, ev);
      const double scale = ref.cwiseAbs().maxCoeff();
      for (int i = 0; i < k; ++i) EXPECT_NEAR(ev[i], ref[i], 1e-13 * scale) << "k " << k << " seed " << seed;
    }
  }
  double ev[7];
  EXPECT_THROW(GramSingularValues::symmetricEigenvalues(Eigen::MatrixXd::Identity(7, 7).eval().data(), 7, ev),
               std::invalid_argument);
}

}  // namespace
}  // namespace vmsim
