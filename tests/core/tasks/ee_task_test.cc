// The ee task is today's resolved-rate law: error, Jacobian rows and feedforward as
// core/kinematics/task_space.h computes them, x = sigma_d_dot + K e.
#include "core/tasks/ee_task.h"

#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"
#include "tests/core/tasks/task_test_support.h"

namespace vmsim {
namespace {

TEST(EeTask, ErrorJacobianAndCommandAreTheSeedsLawPerTaskSpace) {
  const DhChain chain(test::arm7Rows());
  std::mt19937 rng(3);
  const Eigen::VectorXd q = test::gaussianVector(&rng, 7) * 0.5;
  TargetState target;
  target.p = Eigen::Vector3d(0.4, 0.1, 0.6);
  target.v = Eigen::Vector3d(0.1, -0.2, 0.05);
  target.w = Eigen::Vector3d(0.3, 0.0, -0.1);
  target.R = rotationFromRpy(0.1, 0.2, 0.3);
  Matrix6Xd J;
  Eigen::VectorXd qs;
  const TaskInputs in = test::armInputs(chain, q, target, &J, &qs);
  for (TaskSpace s : {TaskSpace::Position, TaskSpace::Pose, TaskSpace::Planar}) {
    EeTaskSettings set;
    set.space = s;
    set.gain = Eigen::VectorXd::Constant(1, 3.0);
    EeTask t(set, 7);
    t.update(in);
    const int m = taskDimension(s);
    ASSERT_EQ(t.dimension(), m);
    EXPECT_EQ(t.jacobian(), Eigen::MatrixXd(J.topRows(m)));
    Frame d;
    d.p = target.p;
    d.R = target.R;
    Eigen::VectorXd e, sd;
    taskError(s, d, in.ee, &e);
    taskVelocity(s, target.v, target.w, &sd);
    EXPECT_EQ(t.error(), e);
    Eigen::VectorXd x;
    t.commandedVelocity(&x);
    EXPECT_LT((x - (sd + 3.0 * e)).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(t.positionError(), s == TaskSpace::Planar ? e.norm() : (target.p - in.ee.p).norm());
  }
}

TEST(EeTask, OpenLoopDropsFeedbackAndNoFeedforwardDropsTheReferenceVelocity) {
  const DhChain chain(test::arm7Rows());
  TargetState target;
  target.p = Eigen::Vector3d(0.4, 0.1, 0.6);
  target.v = Eigen::Vector3d(0.1, -0.2, 0.05);
  Matrix6Xd J;
  Eigen::VectorXd qs;
  const TaskInputs in = test::armInputs(chain, Eigen::VectorXd::Constant(7, 0.3), target, &J, &qs);
  EeTaskSettings open;
  open.open_loop = true;
  EeTask a(open, 7);
  a.update(in);
  Eigen::VectorXd x;
  a.commandedVelocity(&x);
  EXPECT_EQ(x, Eigen::VectorXd(target.v));
  EeTaskSettings noff;
  noff.feedforward = false;
  EeTask b(noff, 7);
  b.update(in);
  b.commandedVelocity(&x);
  EXPECT_LT((x - 2.0 * b.error()).norm(), 1e-15);
}

}  // namespace
}  // namespace vmsim
