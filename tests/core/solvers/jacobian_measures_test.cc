#include "core/solvers/jacobian_measures.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(JacobianMeasures, ManipulabilityIsSqrtDetJJt) {
  Eigen::MatrixXd J(3, 5);
  J << 1, 2, 0, -1, 0.5, 0, 1, 3, 1, -2, 2, 0, 1, 0, 1;
  const JacobianMeasures m = measureJacobian(Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues());
  EXPECT_NEAR(m.manipulability, std::sqrt((J * J.transpose()).determinant()), 1e-10);
  const Eigen::VectorXd ev = (J * J.transpose()).selfadjointView<Eigen::Upper>().eigenvalues();
  EXPECT_NEAR(m.sigma_min, std::sqrt(ev.minCoeff()), 1e-10);
  EXPECT_NEAR(m.condition, std::sqrt(ev.maxCoeff() / ev.minCoeff()), 1e-9);
}

TEST(JacobianMeasures, SingularJacobianHasInfiniteCondition) {
  const JacobianMeasures m = measureJacobian(Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(m.manipulability, 0.0);
  EXPECT_TRUE(std::isinf(m.condition));
}

}  // namespace
}  // namespace vmsim
