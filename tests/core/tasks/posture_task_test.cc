#include "core/tasks/posture_task.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(PostureTask, ErrorIsQdMinusQAndJacobianSelectsTheArmColumns) {
  TaskModel m;
  m.nzeta = 5;
  m.nnu = 2;
  Eigen::VectorXd qd(3), q(3);
  qd << 0.1, -0.2, 0.3;
  q << 0.5, 0.5, 0.5;
  PostureTask t(m, qd, Eigen::VectorXd::Constant(1, 0.5));
  TaskInputs in;
  in.q_arm = &q;
  t.update(in);
  EXPECT_EQ(t.error(), Eigen::VectorXd(qd - q));
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 5);
  J.rightCols(3).setIdentity();
  EXPECT_EQ(t.jacobian(), J);
  Eigen::VectorXd x;
  t.commandedVelocity(&x);
  EXPECT_LT((x - 0.5 * (qd - q)).norm(), 1e-15);
}

TEST(PostureTask, RejectsAPostureOfTheWrongLengthAndBadGains) {
  TaskModel m;
  m.nzeta = 3;
  EXPECT_THROW(PostureTask(m, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(1)), std::logic_error);
  EXPECT_THROW(PostureTask(m, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(2)), std::logic_error);
  EXPECT_THROW(PostureTask(m, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Constant(1, -1.0)),
               std::logic_error);  // 0 is allowed (feedforward only)
}

}  // namespace
}  // namespace vmsim
