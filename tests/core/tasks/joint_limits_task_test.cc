// The set-based joint-limit task: one row per joint, the distance d to the nearer range end
// (J = +e_j at the lower end, -e_j at the upper), acting within the margin: with the switch
// activation a row takes part only where a command breaks d_dot >= K (margin - d); with the
// smooth one every row inside its margin takes part, weighted by a = (1 - cos(pi depth/margin))/2.
#include "core/tasks/joint_limits_task.h"

#include <cmath>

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

TEST(JointLimitsTask, SwitchActivatesOnlyTheRowsWhoseInequalityTheFreeCommandBreaks) {
  Fixture f;
  JointLimitsTask t(f.model, f.ranges, 0.1, Eigen::VectorXd::Constant(1, 2.0), ActivationMode::Switch);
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
  EXPECT_NEAR(t.error()[0], 0.1 - (1.0 - 0.97), 1e-15);  // margin - d, d = hi - q
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(4);
  row[2] = -1.0;  // d_dot = -q_dot at the upper end
  EXPECT_EQ(t.jacobian(), Eigen::MatrixXd(row));
  Eigen::VectorXd x;
  t.commandedVelocity(&x);
  EXPECT_NEAR(x[0], 2.0 * 0.07, 1e-15);
  EXPECT_EQ(t.activation(), nullptr);
  EXPECT_EQ(t.activationLevel(), 1.0);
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
  JointLimitsTask t(f.model, f.ranges, 0.2, Eigen::VectorXd::Ones(1), ActivationMode::Switch);
  f.q << 0.5, 0.06, 0;
  t.update(f.inputs());
  EXPECT_NEAR(t.errorNorm(), 0.01, 1e-15);  // joint 1 is 0.01 inside the upper zone
  Eigen::VectorXd zeta = Eigen::VectorXd::Constant(4, 100.0);
  EXPECT_TRUE(t.activate(zeta));
  EXPECT_FALSE(t.isActive(0));
  EXPECT_TRUE(t.isActive(1));
  EXPECT_NEAR(t.error()[0], 0.05 - (0.1 - 0.06), 1e-15);
}

// Smooth activation: every joint inside its margin takes part, whatever the command, weighted
// by its activation; a joint at the margin's edge has weight 0, one at the range end weight 1.
TEST(JointLimitsTask, SmoothRowsTakePartInsideTheMarginWeightedByTheirActivation) {
  Fixture f;
  JointLimitsTask t(f.model, f.ranges, 0.1, Eigen::VectorXd::Constant(1, 2.0));
  f.q << -0.95, 0.97, 5.0;  // depths 0.05 and 0.07 of a 0.1 margin
  t.update(f.inputs());
  ASSERT_EQ(t.dimension(), 2);
  ASSERT_NE(t.activation(), nullptr);
  const Eigen::VectorXd& a = *t.activation();
  EXPECT_NEAR(a[0], 0.5, 1e-15);  // (1 - cos(pi / 2)) / 2
  EXPECT_NEAR(a[1], 0.5 * (1 - std::cos(M_PI * 0.7)), 1e-15);
  EXPECT_NEAR(t.activationLevel(), a[1], 1e-15);
  EXPECT_FALSE(t.activate(Eigen::VectorXd::Constant(4, 100.0)));  // the command does not decide
  EXPECT_EQ(t.dimension(), 2);
  f.q << -0.9, -1.0, 0;  // at the margin's edge (weight 0: not taking part) and at the range end
  t.update(f.inputs());
  ASSERT_EQ(t.dimension(), 1);
  EXPECT_EQ((*t.activation())[0], 1.0);
  EXPECT_NEAR(t.error()[0], 0.1, 1e-15);
}

}  // namespace
}  // namespace vmsim
