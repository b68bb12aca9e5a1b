#include "core/kinematics/geometric_jacobian.h"

#include <random>

#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"

namespace vmsim {
namespace {

// A random chain with mixed revolute and prismatic joints (fixed seed).
DhChain randomChain(std::mt19937* rng, int n) {
  std::uniform_real_distribution<double> len(-0.5, 0.5), ang(-M_PI, M_PI);
  std::vector<DhRow> rows;
  for (int i = 0; i < n; ++i) {
    DhRow r;
    r.type = (i % 3 == 2) ? JointType::Prismatic : JointType::Revolute;
    r.d = len(*rng);
    r.a = len(*rng);
    r.alpha = ang(*rng);
    r.theta = ang(*rng);
    rows.push_back(r);
  }
  const Eigen::Isometry3d tool(Eigen::Translation3d(0.05, -0.02, 0.1));
  return DhChain(rows, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.2, 0.3)), tool);
}

// Central finite differences of the forward kinematics: linear rows from the position,
// angular rows from the rotation vector of R(q + h e_i) R(q - h e_i)^T / (2h).
Matrix6Xd finiteDifferenceJacobian(const DhChain& chain, const Eigen::VectorXd& q, double h) {
  Matrix6Xd J(6, chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d Tp = chain.forward(qp), Tm = chain.forward(qm);
    J.col(i) << (Tp.translation() - Tm.translation()) / (2 * h),
        rotationVector(Tp.linear() * Tm.linear().transpose()) / (2 * h);
  }
  return J;
}

TEST(GeometricJacobian, EqualsFiniteDifferencesForRevoluteAndPrismaticJoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> qd(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const DhChain chain = randomChain(&rng, 7);
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = qd(rng);
    const Matrix6Xd J = geometricJacobian(chain, q);
    const Matrix6Xd Jfd = finiteDifferenceJacobian(chain, q, 1e-6);
    // Central differences: truncation O(h^2) ~ 1e-12, rounding ~ eps / h ~ 1e-10.
    EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial << "\nJ=\n" << J << "\nFD=\n" << Jfd;
  }
}

TEST(GeometricJacobian, PrismaticColumnIsAxisAndZeroRotation) {
  DhChain chain({{JointType::Revolute, 0, 1, M_PI / 2, 0, ""}, {JointType::Prismatic, 0, 0, 0, 0, ""}});
  const Matrix6Xd J = geometricJacobian(chain, Eigen::Vector2d(0.3, 0.2));
  const Eigen::Vector3d z1 = chain.frames(Eigen::Vector2d(0.3, 0.2))[1].linear().col(2);
  EXPECT_TRUE(J.col(1).head<3>().isApprox(z1));
  EXPECT_TRUE(J.col(1).tail<3>().isZero());
}

// Seeds, lecture 2, 4.1: J of the planar 2-link arm and det J = a1 a2 sin(theta2).
TEST(GeometricJacobian, PlanarTwoLinkMatchesClosedFormAndDeterminant) {
  const double a1 = 1.0, a2 = 0.75;
  DhChain chain({{JointType::Revolute, 0, a1, 0, 0, ""}, {JointType::Revolute, 0, a2, 0, 0, ""}});
  for (double t1 : {-1.0, 0.0, 0.7}) {
    for (double t2 : {-2.5, -0.3, 0.0, 0.9, M_PI}) {
      const Matrix6Xd J = geometricJacobian(chain, Eigen::Vector2d(t1, t2));
      Eigen::Matrix2d expected;
      expected << -a1 * std::sin(t1) - a2 * std::sin(t1 + t2), -a2 * std::sin(t1 + t2),
          a1 * std::cos(t1) + a2 * std::cos(t1 + t2), a2 * std::cos(t1 + t2);
      const Eigen::Matrix2d Jxy = J.topRows<2>();
      EXPECT_TRUE(Jxy.isApprox(expected, 1e-12) || (Jxy - expected).norm() < 1e-12);
      EXPECT_NEAR(Jxy.determinant(), a1 * a2 * std::sin(t2), 1e-12);
    }
  }
}

TEST(GeometricJacobian, ModifiedDhEqualsFiniteDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const DhChain s = randomChain(&rng, 6);
    const DhChain chain(s.rows(), s.base(), s.tool(), DhConvention::Modified);
    std::uniform_real_distribution<double> qd(-2, 2);
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = qd(rng);
    const Matrix6Xd J = geometricJacobian(chain, q);
    EXPECT_LT((J - finiteDifferenceJacobian(chain, q, 1e-6)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

}  // namespace
}  // namespace vmsim
