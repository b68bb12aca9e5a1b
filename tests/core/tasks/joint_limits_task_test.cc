// The set-based joint-limit task: zones within the margin of a range end, the inequality
// q_dot >= K (lo + margin - q) (lower end; mirrored at the upper end), rows active only
// where a command breaks it.
#include "core/tasks/joint_limits_task.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

struct Fixture {
  TaskModel model;
  JointRanges ranges = JointRanges::unlimited(3);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  Fixture() {
    model.nzeta = 4;  // one vehicle DOF first
    model.nnu = 1;
    ranges.lo << -1.0, -1.0, -INFINITY;
    ranges.hi << 1.0, 1.0, INFINITY;
  }
  TaskInputs inputs() {
    TaskInputs in;
    in.q_arm = &q;
    return in;
  }
};

TEST(JointLimitsTask, ActivatesOnlyTheRowsWhoseInequalityTheFreeCommandBreaks) {
  Fixture f;
  JointLimitsTask t(f.model, f.ranges, 0.1, Eigen::VectorXd::Constant(1, 2.0));
  f.q << -0.95, 0.97, 5.0;  // joint 0 in the lower zone (depth 0.05), joint 1 in the upper (0.07)
  t.update(f.inputs());
  EXPECT_EQ(t.dimension(), 0);
  EXPECT_NEAR(t.errorNorm(), std::hypot(0.05, 0.07), 1e-12);
  Eigen::VectorXd zeta(4);
  // joint 0 moves out of its zone faster than K * depth = 0.1: no row; joint 1 moves further in
  zeta << 7.0, 0.2, 0.3, -9.0;
  EXPECT_TRUE(t.activate(zeta));
  ASSERT_EQ(t.dimension(), 1);
  EXPECT_FALSE(t.isActive(0));
  EXPECT_TRUE(t.isActive(1));
  EXPECT_NEAR(t.error()[0], 0.9 - 0.97, 1e-15);
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(4);
  row[2] = 1.0;
  EXPECT_EQ(t.jacobian(), Eigen::MatrixXd(row));
  Eigen::VectorXd x;
  t.commandedVelocity(&x);
  EXPECT_NEAR(x[0], 2.0 * (0.9 - 0.97), 1e-15);
  // a command that moves joint 0 out slower than 0.1 adds its row; the unlimited joint never
  zeta << 0, 0.05, 0, -100;
  EXPECT_TRUE(t.grow(zeta));
  EXPECT_EQ(t.dimension(), 2);
  EXPECT_FALSE(t.grow(zeta));
  t.deactivateAll();
  EXPECT_EQ(t.dimension(), 0);
}

TEST(JointLimitsTask, OutsideTheZonesNothingIsActiveAndTheMarginIsCappedAtHalfTheRange) {
  Fixture f;
  f.ranges.lo[1] = 0.0;
  f.ranges.hi[1] = 0.1;  // narrower than two margins: the zones meet at 0.05
  JointLimitsTask t(f.model, f.ranges, 0.2, Eigen::VectorXd::Ones(1));
  f.q << 0.5, 0.06, 0;
  t.update(f.inputs());
  EXPECT_NEAR(t.errorNorm(), 0.01, 1e-15);  // joint 1 is 0.01 inside the upper zone
  Eigen::VectorXd zeta = Eigen::VectorXd::Constant(4, 100.0);
  EXPECT_TRUE(t.activate(zeta));
  EXPECT_FALSE(t.isActive(0));
  EXPECT_TRUE(t.isActive(1));
  EXPECT_NEAR(t.error()[0], 0.05 - 0.06, 1e-15);
}

}  // namespace
}  // namespace vmsim
