// The analytic manipulability gradient against central finite differences of
// w(q) = sqrt(det(J_t J_t^T)) on DH chains (geometricJacobian), revolute and prismatic.
#include "core/tasks/manipulability_task.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/core/tasks/task_test_support.h"

namespace vmsim {
namespace {

double manipulabilityAt(const DhChain& chain, const Eigen::VectorXd& q, TaskSpace s) {
  const Matrix6Xd J = geometricJacobian(chain, q);
  const int m = taskDimension(s);
  return std::sqrt((J.topRows(m) * J.topRows(m).transpose()).determinant());
}

void expectGradientMatchesFiniteDifferences(const DhChain& chain, TaskSpace s, unsigned seed) {
  std::vector<bool> revolute;
  for (const DhRow& r : chain.rows()) revolute.push_back(r.type == JointType::Revolute);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = test::gaussianVector(&rng, chain.dof()) * 0.8;
    Eigen::VectorXd g;
    const double w = manipulabilityGradient(s, geometricJacobian(chain, q), revolute, &g);
    EXPECT_NEAR(w, manipulabilityAt(chain, q, s), 1e-12);
    Eigen::VectorXd fd(chain.dof());
    const double h = 1e-6;
    for (int k = 0; k < chain.dof(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      fd[k] = (manipulabilityAt(chain, qp, s) - manipulabilityAt(chain, qm, s)) / (2 * h);
    }
    EXPECT_LT((g - fd).norm(), 1e-7 * std::max(1.0, fd.norm())) << toString(s) << "\n"
                                                                << g.transpose() << "\n"
                                                                << fd.transpose();
  }
}

TEST(ManipulabilityGradient, MatchesFiniteDifferencesOnTheSevenDofArm) {
  const DhChain arm7(test::arm7Rows());
  expectGradientMatchesFiniteDifferences(arm7, TaskSpace::Position, 1);
  expectGradientMatchesFiniteDifferences(arm7, TaskSpace::Pose, 2);
}

TEST(ManipulabilityGradient, MatchesFiniteDifferencesWithAPrismaticJoint) {
  std::vector<DhRow> rows(4);
  rows[0] = {JointType::Revolute, 0.5, 0.45, 0.0, 0.0, "", -INFINITY, INFINITY};
  rows[1] = {JointType::Prismatic, 0.1, 0.0, M_PI / 2, 0.3, "", -INFINITY, INFINITY};
  rows[2] = {JointType::Revolute, 0.0, 0.35, -M_PI / 2, 0.0, "", -INFINITY, INFINITY};
  rows[3] = {JointType::Revolute, 0.2, 0.1, 0.4, 0.0, "", -INFINITY, INFINITY};
  const DhChain chain(rows);
  expectGradientMatchesFiniteDifferences(chain, TaskSpace::Position, 3);
  expectGradientMatchesFiniteDifferences(chain, TaskSpace::Planar, 4);
}

TEST(ManipulabilityTask, AscendsAlongTheGradientOfTheArmColumns) {
  const DhChain arm7(test::arm7Rows());
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.4);
  ManipulabilityTask t(test::armModel(arm7, q), TaskSpace::Position, Eigen::VectorXd::Constant(1, 0.2));
  Matrix6Xd J;
  Eigen::VectorXd qs;
  t.update(test::armInputs(arm7, q, TargetState(), &J, &qs));
  Eigen::VectorXd x;
  t.commandedVelocity(&x);
  // a small step along x raises w by ~ |grad|^2 K h
  const double h = 1e-4;
  const double dw = manipulabilityAt(arm7, q + h * x, TaskSpace::Position) - t.manipulability();
  EXPECT_NEAR(dw, h * 0.2 * t.error().squaredNorm(), 1e-3 * h * 0.2 * t.error().squaredNorm());
  EXPECT_DOUBLE_EQ(t.errorNorm(), t.error().norm());
}

}  // namespace
}  // namespace vmsim
