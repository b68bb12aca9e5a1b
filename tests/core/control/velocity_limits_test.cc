#include "core/control/velocity_limits.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(VelocityLimits, ScalingKeepsDirectionAndMeetsTheTightestLimit) {
  Eigen::VectorXd z = Eigen::Vector3d(2.0, -6.0, 1.0);
  const Eigen::Vector3d original(2.0, -6.0, 1.0);
  const double s = scaleToVelocityLimits(Eigen::Vector3d(1.0, 2.0, 5.0), &z);
  EXPECT_NEAR(s, 1.0 / 3.0, 1e-15);  // joint 2: 2 / 6
  EXPECT_NEAR(z[1], -2.0, 1e-15);
  EXPECT_NEAR(z.normalized().dot(original.normalized()), 1.0, 1e-15);
  EXPECT_LE(std::abs(z[0]), 1.0);
}

TEST(VelocityLimits, WithinLimitsIsUntouched) {
  Eigen::VectorXd z = Eigen::Vector2d(0.5, -0.5);
  EXPECT_EQ(scaleToVelocityLimits(Eigen::Vector2d(1, 1), &z), 1.0);
  EXPECT_EQ(z, Eigen::VectorXd(Eigen::Vector2d(0.5, -0.5)));
  EXPECT_EQ(scaleToVelocityLimits(Eigen::VectorXd(), &z), 1.0);
}

}  // namespace
}  // namespace vmsim
