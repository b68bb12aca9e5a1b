#include "core/control/joint_ranges.h"

#include <cmath>

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(JointRanges, MarginIsTheClosestApproachOverLimitedJoints) {
  JointRanges r = JointRanges::unlimited(3);
  r.lo << -1, 0, -INFINITY;
  r.hi << 1, 2, INFINITY;
  EXPECT_TRUE(r.anyLimited());
  EXPECT_DOUBLE_EQ(r.margin(Eigen::Vector3d(0.7, 0.5, 100)), 0.3);
  EXPECT_DOUBLE_EQ(r.margin(Eigen::Vector3d(0.7, 2.5, 100)), -0.5);
  EXPECT_FALSE(JointRanges::unlimited(2).anyLimited());
  EXPECT_TRUE(std::isinf(JointRanges::unlimited(2).margin(Eigen::Vector2d(0, 0))));
}

}  // namespace
}  // namespace vmsim
