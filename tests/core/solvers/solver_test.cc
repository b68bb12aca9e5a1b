// The velocity solvers against independent computations (Eigen's own decompositions and
// the closed-form identities of the seeds' formulas), on fixed random matrices.
#include "core/solvers/solver.h"

#include <algorithm>
#include <random>
#include <string>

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

// A random m x n matrix (the SVD of randomMatrix(m, n, seed)) with its singular values set to
// LinSpaced(min(m, n), 1.5, 0.5), the smallest replaced by sigma_min.
Eigen::MatrixXd withSingularValues(int m, int n, unsigned seed, double sigma_min) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> base(randomMatrix(m, n, seed), Eigen::ComputeThinU | Eigen::ComputeThinV);
  const int k = std::min(m, n);
  Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(k, 1.5, 0.5);
  s[k - 1] = sigma_min;
  return base.matrixU() * s.asDiagonal() * base.matrixV().transpose();
}

// The stretched planar 2-link arm (theta2 = 0): rank 1, det J = a1 a2 sin(0) = 0.
Eigen::MatrixXd stretchedPlanarJacobian() {
  Eigen::MatrixXd J(2, 2);
  J << 0, 0, 1.75, 0.75;
  return J;
}

TEST(InverseSolver, SolvesSquareFullRankExactly) {
  const Eigen::MatrixXd J = randomMatrix(6, 6, 1);
  const Eigen::VectorXd x = randomMatrix(6, 1, 2);
  auto s = makeSolver(SolverMethod::Inverse, {});
  SolveResult r;
  s->solve(J, x, &r);
  EXPECT_EQ(r.status, SolveStatus::Ok);
  EXPECT_LT((J * r.zeta - x).norm(), 1e-10);
}

TEST(InverseSolver, ReportsSingularityInsteadOfNaN) {
  auto s = makeSolver(SolverMethod::Inverse, {});
  SolveResult r;
  s->solve(stretchedPlanarJacobian(), Eigen::Vector2d(1.0, 0.0), &r);
  EXPECT_EQ(r.status, SolveStatus::Failed);
  EXPECT_TRUE(r.zeta.allFinite());
  EXPECT_TRUE(r.zeta.isZero());
}

TEST(InverseSolver, RefusesNonSquareJacobian) {
  auto s = makeSolver(SolverMethod::Inverse, {});
  SolveResult r;
  s->solve(randomMatrix(3, 6, 3), Eigen::Vector3d(1, 2, 3), &r);
  EXPECT_EQ(r.status, SolveStatus::Failed);
  EXPECT_EQ(r.zeta.size(), 6);
}

TEST(PinvSolver, EqualsEigenCompleteOrthogonalDecompositionPseudoInverse) {
  for (auto [m, n] : {std::pair{3, 6}, std::pair{6, 6}, std::pair{6, 4}}) {
    const Eigen::MatrixXd J = randomMatrix(m, n, static_cast<unsigned>(10 * m + n));
    const Eigen::VectorXd x = randomMatrix(m, 1, 7);
    auto s = makeSolver(SolverMethod::Pinv, {});
    SolveResult r;
    s->solve(J, x, &r);
    const Eigen::MatrixXd Jpinv = J.completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_LT((r.zeta - Jpinv * x).norm(), 1e-10) << m << "x" << n;
    EXPECT_EQ(r.status, SolveStatus::Ok);
  }
}

TEST(PinvSolver, DropsSingularDirectionAndReportsDegraded) {
  auto s = makeSolver(SolverMethod::Pinv, {});
  SolveResult r;
  // Stretched arm: the singular direction is x (radial); motion along y is still possible.
  s->solve(stretchedPlanarJacobian(), Eigen::Vector2d(1.0, 0.5), &r);
  EXPECT_EQ(r.status, SolveStatus::Degraded);
  EXPECT_TRUE(r.zeta.allFinite());
  EXPECT_NEAR((stretchedPlanarJacobian() * r.zeta).y(), 0.5, 1e-12);
}

TEST(TransposeSolver, IsScaledTranspose) {
  SolverOptions o;
  o.transpose_gain = 0.5;
  const Eigen::MatrixXd J = randomMatrix(3, 5, 4);
  const Eigen::VectorXd x = randomMatrix(3, 1, 5);
  auto s = makeSolver(SolverMethod::Transpose, o);
  SolveResult r;
  s->solve(J, x, &r);
  EXPECT_LT((r.zeta - 0.5 * J.transpose() * x).norm(), 1e-14);
  // zeta = alpha J^T x, so the task-space velocity it gives along x is x^T J zeta =
  // alpha |J^T x|^2 (> 0 for J^T x != 0: a descent direction for |x - J zeta|^2).
  const double alpha_norm2 = 0.5 * (J.transpose() * x).squaredNorm();
  ASSERT_GT(alpha_norm2, 1e-3);  // J^T x != 0 for these random J and x
  EXPECT_NEAR(x.dot(J * r.zeta), alpha_norm2, 1e-12 * alpha_norm2);
}

TEST(DlsSolver, EqualsSeedsFormulaAndTikhonovForm) {
  SolverOptions o;
  o.damping = 0.3;
  const Eigen::MatrixXd J = randomMatrix(3, 6, 6);
  const Eigen::VectorXd x = randomMatrix(3, 1, 8);
  auto s = makeSolver(SolverMethod::Dls, o);
  SolveResult r;
  s->solve(J, x, &r);
  const double l2 = o.damping * o.damping;
  // Seeds 4.2: zeta = J^T (J J^T + lambda^2 I)^-1 x
  const Eigen::VectorXd seeds =
      J.transpose() * (J * J.transpose() + l2 * Eigen::MatrixXd::Identity(3, 3)).inverse() * x;
  // The same as the minimiser of |J z - x|^2 + lambda^2 |z|^2: (J^T J + lambda^2 I)^-1 J^T x
  const Eigen::VectorXd tikhonov =
      (J.transpose() * J + l2 * Eigen::MatrixXd::Identity(6, 6)).ldlt().solve(J.transpose() * x);
  EXPECT_LT((r.zeta - seeds).norm(), 1e-12);
  EXPECT_LT((r.zeta - tikhonov).norm(), 1e-12);
}

TEST(DlsSolver, StaysBoundedAtSingularity) {
  // |zeta| <= |x| max_sigma sigma / (sigma^2 + lambda^2) <= |x| / (2 lambda).
  for (double lambda : {0.01, 0.1, 0.5}) {
    SolverOptions o;
    o.damping = lambda;
    auto s = makeSolver(SolverMethod::Dls, o);
    SolveResult r;
    const Eigen::Vector2d x(1.0, 0.0);
    s->solve(stretchedPlanarJacobian(), x, &r);
    EXPECT_TRUE(r.zeta.allFinite());
    EXPECT_LE(r.zeta.norm(), x.norm() / (2 * lambda) + 1e-12);
    EXPECT_EQ(r.status, SolveStatus::Degraded);
  }
}

// The status against sigma_min of the exact SVD, just below and above singular_threshold, on
// every path: the fixed-size ones (6, 3, 2 rows, certificate on G = J J^T), the general one
// (4 rows; more rows than DOFs) and the weighted one (the status is about J itself).
TEST(DlsSolver, StatusMatchesTheExactSigmaMinAtTheThresholdOnEveryPath) {
  SolverOptions o;
  o.singular_threshold = 0.02;
  o.weights = Eigen::VectorXd::LinSpaced(6, 0.5, 3.0);
  struct Case {
    SolverMethod method;
    int m, n;
  };
  for (const Case c : {Case{SolverMethod::Dls, 6, 8}, Case{SolverMethod::Dls, 3, 5}, Case{SolverMethod::Dls, 2, 4},
                       Case{SolverMethod::Dls, 4, 6}, Case{SolverMethod::Dls, 7, 5}, Case{SolverMethod::Wdls, 6, 6},
                       Case{SolverMethod::Wdls, 3, 6}}) {
    SolverOptions oc = o;
    if (c.method == SolverMethod::Dls) oc.weights = Eigen::VectorXd();
    auto solver = makeSolver(c.method, oc);
    for (double rel : {-0.1, -1e-6, 1e-6, 0.1}) {
      const Eigen::MatrixXd J =
          withSingularValues(c.m, c.n, static_cast<unsigned>(40 + c.m), o.singular_threshold * (1 + rel));
      const double exact_min = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
      SolveResult r;
      solver->solve(J, randomMatrix(c.m, 1, 3), &r);
      EXPECT_EQ(r.status, exact_min < o.singular_threshold ? SolveStatus::Degraded : SolveStatus::Ok)
          << toString(c.method) << " " << c.m << "x" << c.n << " " << rel;
    }
  }
}

TEST(WeightedDlsSolver, EqualsWeightedTikhonovMinimiser) {
  SolverOptions o;
  o.damping = 0.2;
  o.weights = Eigen::VectorXd(5);
  o.weights << 10, 10, 1, 1, 0.5;
  const Eigen::MatrixXd J = randomMatrix(3, 5, 9);
  const Eigen::VectorXd x = randomMatrix(3, 1, 10);
  auto s = makeSolver(SolverMethod::Wdls, o);
  SolveResult r;
  s->solve(J, x, &r);
  // argmin |J z - x|^2 + lambda^2 z^T W z = (J^T J + lambda^2 W)^-1 J^T x
  const Eigen::MatrixXd W = o.weights.asDiagonal();
  const Eigen::VectorXd expected = (J.transpose() * J + 0.04 * W).ldlt().solve(J.transpose() * x);
  EXPECT_LT((r.zeta - expected).norm(), 1e-12);
}

TEST(WeightedDlsSolver, HeavierWeightMovesLess) {
  Eigen::MatrixXd J(1, 2);
  J << 1, 1;  // two redundant DOFs doing the same thing
  SolverOptions o;
  o.damping = 0.01;
  o.weights = Eigen::Vector2d(1.0, 9.0);
  auto s = makeSolver(SolverMethod::Wdls, o);
  SolveResult r;
  s->solve(J, Eigen::VectorXd::Constant(1, 1.0), &r);
  // Minimum weighted norm: z_i proportional to 1 / w_i.
  EXPECT_NEAR(r.zeta[0] / r.zeta[1], 9.0, 1e-9);
}

// Variable damping: where sigma_min >= damping_region the solve is the exact pseudo-inverse
// J^T (J J^T)^-1 (to 1e-12, against Eigen's COD), on the fixed and the general path; below it
// lambda^2 = damping^2 (1 - (sigma_min / eps)^2): the Tikhonov solution with that lambda.
TEST(DlsSolver, VariableDampingIsThePseudoInverseAboveTheRegionAndTikhonovBelow) {
  SolverOptions o;
  o.damping = 0.1;
  o.damping_region = 0.2;
  auto solver = makeSolver(SolverMethod::Dls, o);
  for (int m : {6, 3, 4}) {
    for (double sigma_min : {0.5, 0.2 * (1 + 1e-3), 0.1, 0.02}) {
      const Eigen::MatrixXd J = withSingularValues(m, m + 3, static_cast<unsigned>(70 + m), sigma_min);
      const Eigen::VectorXd x = randomMatrix(m, 1, 71);
      SolveResult r;
      solver->solve(J, x, &r);
      Eigen::VectorXd expected;
      if (sigma_min >= o.damping_region) {
        expected = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).pseudoInverse() * x;
        EXPECT_LT((r.zeta - expected).norm(), 1e-12 * expected.norm()) << m << " " << sigma_min;
      } else {
        const double ratio = sigma_min / o.damping_region;
        const double lambda2 = o.damping * o.damping * (1 - ratio * ratio);
        const Eigen::MatrixXd A = J * J.transpose() + lambda2 * Eigen::MatrixXd::Identity(m, m);
        expected = J.transpose() * A.llt().solve(x);
        EXPECT_LT((r.zeta - expected).norm(), 1e-9 * expected.norm()) << m << " " << sigma_min;
      }
    }
  }
}

// SDLS (Buss & Kim 2005): every mode's share and the command are bounded by gamma_max through
// a singularity (the stretched planar arm and a nearly singular 6 x 7 Jacobian), and well away
// from singularities with a large gamma_max it is the pseudo-inverse.
TEST(SdlsSolver, StaysWithinGammaMaxThroughASingularityAndIsThePseudoInverseAwayFromIt) {
  SolverOptions o;
  o.sdls_gamma_max = M_PI / 4;
  auto sdls = makeSolver(SolverMethod::Sdls, o);
  for (double sigma_min : {1e-9, 1e-4, 1e-2, 0.3}) {
    const Eigen::MatrixXd J = withSingularValues(6, 7, 81, sigma_min);
    SolveResult r;
    sdls->solve(J, 5.0 * randomMatrix(6, 1, 82), &r);
    EXPECT_LE(r.zeta.cwiseAbs().maxCoeff(), o.sdls_gamma_max * (1 + 1e-12)) << sigma_min;
    EXPECT_EQ(r.status, sigma_min < o.singular_threshold ? SolveStatus::Degraded : SolveStatus::Ok);
  }
  SolveResult stretched;
  sdls->solve(stretchedPlanarJacobian(), Eigen::Vector2d(1.0, 0.3), &stretched);
  EXPECT_LE(stretched.zeta.cwiseAbs().maxCoeff(), o.sdls_gamma_max * (1 + 1e-12));
  EXPECT_TRUE(stretched.zeta.allFinite());
  o.sdls_gamma_max = 1e6;
  const Eigen::MatrixXd J = withSingularValues(3, 6, 83, 0.8);
  const Eigen::VectorXd x = randomMatrix(3, 1, 84);
  SolveResult r;
  makeSolver(SolverMethod::Sdls, o)->solve(J, 0.01 * x, &r);
  const Eigen::VectorXd pinv = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).pseudoInverse() * (0.01 * x);
  EXPECT_LT((r.zeta - pinv).norm(), 1e-12);
}

TEST(MakeSolver, EveryMethodOfTheNameTableHasItsSolver) {
  // Unknown names never reach makeSolver: the schema rejects them (tests/app/cli_test.cc).
  const Eigen::MatrixXd J = randomMatrix(3, 3, 11);
  const Eigen::VectorXd x = randomMatrix(3, 1, 12);
  for (const ChoiceName<SolverMethod>& c : ChoiceTable<SolverMethod>::names) {
    auto s = makeSolver(c.value, {});
    ASSERT_NE(s, nullptr) << c.name;
    SolveResult r;
    s->solve(J, x, &r);
    EXPECT_EQ(r.zeta.size(), 3) << c.name;
  }
}

}  // namespace
}  // namespace vmsim
