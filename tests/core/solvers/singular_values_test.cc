#include "core/solvers/singular_values.h"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/kinematics/dh.h"
#include "core/kinematics/geometric_jacobian.h"

namespace vmsim {
namespace {

constexpr double kEps = 2.220446049250313e-16;

// A random orthonormal k x k matrix (QR of a Gaussian matrix), fixed seed.
Eigen::MatrixXd randomOrthonormal(int k, std::mt19937* rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(k, k);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = g(*rng);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ() * Eigen::MatrixXd::Identity(k, k);
}

// J = U diag(s) V^T (m x n) with the given singular values (descending, size min(m, n)).
Eigen::MatrixXd withSingularValues(int m, int n, const Eigen::VectorXd& s, std::mt19937* rng) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(m, n);
  for (Eigen::Index i = 0; i < s.size(); ++i) S(i, i) = s[i];
  return randomOrthonormal(m, rng) * S * randomOrthonormal(n, rng).transpose();
}

// Below the condition limit the Gram eigenvalues give sigma_i to the first-order bound
// |d sigma_i| / sigma_i <~ c eps (sigma_1 / sigma_i)^2 (the eigenvalues of J J^T are backward
// stable to eps ||J||^2); checked against the singular values J was built from.
TEST(SingularValues, GramValuesMeetTheirErrorBoundBelowTheConditionLimit) {
  std::mt19937 rng(7);
  const int shapes[][2] = {{6, 6}, {6, 7}, {6, 12}, {3, 7}, {2, 9}, {7, 3}};
  for (const auto& shape : shapes) {
    const int m = shape[0], n = shape[1], k = std::min(m, n);
    for (double kappa : {1.0, 3.0, 40.0, 700.0, 999.0}) {
      Eigen::VectorXd s(k);  // geometric from 2 down to 2 / kappa
      for (int i = 0; i < k; ++i) s[i] = 2.0 * std::pow(kappa, -static_cast<double>(i) / std::max(1, k - 1));
      const Eigen::MatrixXd J = withSingularValues(m, n, s, &rng);
      SingularValues sv;
      Eigen::VectorXd out;
      sv.compute(J, &out);
      ASSERT_EQ(out.size(), k);
      EXPECT_FALSE(sv.lastWasExact()) << m << "x" << n << " kappa " << kappa;
      for (int i = 0; i < k; ++i) {
        const double bound = 64 * kEps * (s[0] / s[i]) * (s[0] / s[i]);
        EXPECT_LE(std::abs(out[i] - s[i]) / s[i], bound) << m << "x" << n << " kappa " << kappa << " i " << i;
      }
    }
  }
}

// Above the limit (near a singularity) and for rank-deficient or zero Jacobians the values
// are the exact JacobiSVD's, bit for bit: a rank-deficient J has sigma_min ~ eps, not the
// ~sqrt(eps) the Gram matrix would give.
TEST(SingularValues, IllConditionedJacobiansFallBackToTheExactSvd) {
  std::mt19937 rng(11);
  for (double kappa : {1.001e3, 1e6, 1e12}) {
    Eigen::VectorXd s(6);
    s << 1.5, 1.0, 0.7, 0.4, 0.2, 1.5 / kappa;
    const Eigen::MatrixXd J = withSingularValues(6, 7, s, &rng);
    SingularValues sv;
    Eigen::VectorXd out;
    sv.compute(J, &out);
    EXPECT_TRUE(sv.lastWasExact()) << kappa;
    EXPECT_EQ(out, Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues());
  }
  Eigen::MatrixXd rank5 = withSingularValues(6, 6, (Eigen::VectorXd(6) << 1, 1, 1, 1, 1, 0).finished(), &rng);
  SingularValues sv;
  Eigen::VectorXd out;
  sv.compute(rank5, &out);
  EXPECT_TRUE(sv.lastWasExact());
  EXPECT_LT(out[5], 1e-14);
  sv.compute(Eigen::MatrixXd::Zero(6, 7), &out);
  EXPECT_TRUE(sv.lastWasExact());
  EXPECT_EQ(out, Eigen::VectorXd::Zero(6));
  sv.compute(Eigen::MatrixXd(0, 7), &out);
  EXPECT_EQ(out.size(), 0);
}

// On a real arm (the iiwa-class 7-DOF DH table) over random poses the Gram values agree
// with an independent JacobiSVD of the same Jacobian to the bound above.
TEST(SingularValues, MatchesJacobiSvdOnArmJacobians) {
  const double h = 1.5707963267948966;
  const double d[7] = {0.34, 0, 0.4, 0, 0.4, 0, 0.126}, alpha[7] = {-h, h, h, -h, -h, h, 0};
  std::vector<DhRow> rows(7);
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].d = d[i];
    rows[i].alpha = alpha[i];
  }
  const DhChain chain(rows);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  SingularValues sv;
  Eigen::VectorXd out;
  int gram = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = u(rng);
    const Eigen::MatrixXd J = geometricJacobian(chain, q);
    sv.compute(J, &out);
    const Eigen::VectorXd exact = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
    if (!sv.lastWasExact()) ++gram;
    for (int i = 0; i < 6; ++i) {
      const double bound = 64 * kEps * (exact[0] / exact[i]) * (exact[0] / exact[i]);
      EXPECT_LE(std::abs(out[i] - exact[i]), bound * exact[i] + 4 * kEps * exact[0]) << trial << " " << i;
    }
  }
  EXPECT_GT(gram, 150);  // most random poses are well conditioned: the fast path is the common one
}

// The Cholesky certificate sigma_min >= s: never wrong (a `true` holds for the singular values
// J was built from and for those compute() gives), and it decides wherever s is a little
// (1e-4 relative) below sigma_min and the condition is moderate; just above sigma_min it
// never claims. Shapes with k = 6, 3, 2 (fixed size) and k = 4 (dynamic).
TEST(SingularValues, CertificateIsNeverWrongAndDecidesJustBelowSigmaMin) {
  std::mt19937 rng(11);
  const int shapes[][2] = {{6, 6}, {6, 9}, {3, 7}, {2, 5}, {7, 3}, {4, 8}};
  int decided = 0, cases = 0;
  for (const auto& shape : shapes) {
    const int m = shape[0], n = shape[1], k = std::min(m, n);
    for (double kappa : {1.0, 10.0, 300.0, 1e3, 1e5}) {
      for (double scale : {1e-3, 1.0, 50.0}) {
        Eigen::VectorXd s(k);
        for (int i = 0; i < k; ++i) s[i] = scale * std::pow(kappa, -static_cast<double>(i) / std::max(1, k - 1));
        const Eigen::MatrixXd J = withSingularValues(m, n, s, &rng);
        SingularValues sv;
        Eigen::VectorXd computed;
        sv.compute(J, &computed);
        const double sigma_min = s[k - 1];
        for (double rel : {-0.5, -1e-3, -1e-4, -1e-7, 0.0, 1e-9, 1e-6, 1e-3, 0.5}) {
          const double bound = sigma_min * (1 + rel);
          ++cases;
          const bool certain = sv.certainlyAtLeast(J, bound);
          if (certain) {
            EXPECT_GE(sigma_min, bound) << m << "x" << n << " kappa " << kappa << " rel " << rel;
            EXPECT_GE(computed.minCoeff(), bound) << m << "x" << n << " kappa " << kappa << " rel " << rel;
            ++decided;
          }
          if (rel >= 0) {
            EXPECT_FALSE(certain) << m << "x" << n << " kappa " << kappa << " rel " << rel;
          }
          if (rel <= -1e-4 && kappa <= 1e3) {
            EXPECT_TRUE(certain) << m << "x" << n << " kappa " << kappa << " rel " << rel;
          }
        }
      }
    }
  }
  EXPECT_GT(decided, cases / 4);
}

TEST(SingularValues, CertificateEdgeCases) {
  SingularValues sv;
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(6, 7);
  EXPECT_TRUE(sv.certainlyAtLeast(zero, 0.0));  // sigma >= 0 always
  EXPECT_TRUE(sv.certainlyAtLeast(zero, -1.0));
  EXPECT_FALSE(sv.certainlyAtLeast(zero, 1e-300));
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 7);
  EXPECT_TRUE(sv.certainlyAtLeast(J, 0.99));
  EXPECT_FALSE(sv.certainlyAtLeast(J, std::numeric_limits<double>::infinity()));
  J(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(sv.certainlyAtLeast(J, 0.5));
  // Far below the floor (s^2 < 1e-8 trace) the test cannot decide: no claim, even where true.
  EXPECT_FALSE(sv.certainlyAtLeast(Eigen::MatrixXd::Identity(3, 3), 1e-5));
  EXPECT_FALSE(sv.certainlyAtLeast(Eigen::MatrixXd(0, 4), 1.0));
}

}  // namespace
}  // namespace vmsim
