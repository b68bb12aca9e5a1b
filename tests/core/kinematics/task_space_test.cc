#include "core/kinematics/task_space.h"

#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"

namespace vmsim {
namespace {

TEST(TaskSpace, DimensionsAndJacobianRows) {
  Matrix6Xd J = Matrix6Xd::Random(6, 4);
  Eigen::MatrixXd Jt;
  taskJacobian(TaskSpace::Planar, J, &Jt);
  EXPECT_EQ(Jt, J.topRows(2));
  taskJacobian(TaskSpace::Position, J, &Jt);
  EXPECT_EQ(Jt, J.topRows(3));
  taskJacobian(TaskSpace::Pose, J, &Jt);
  EXPECT_EQ(Jt, Eigen::MatrixXd(J));
  EXPECT_EQ(taskDimension(TaskSpace::Pose), 6);
}

// For the pose task, moving the actual frame by a small twist [v; w] dt changes the
// error by -[v; w] dt to first order: d e / dt = sigma_d_dot - J zeta, as in the seeds.
TEST(TaskSpace, PoseErrorDecreasesByTheTwistApplied) {
  Frame desired{Eigen::Vector3d(0.4, 0.1, 0.3), rotationFromRpy(0.3, -0.2, 0.8)};
  Frame actual{Eigen::Vector3d(0.38, 0.12, 0.31), rotationFromRpy(0.25, -0.15, 0.7)};
  const Eigen::Vector3d v(0.1, -0.2, 0.05), w(0.3, 0.1, -0.2);
  const double dt = 1e-6;
  Eigen::VectorXd e0, e1;
  taskError(TaskSpace::Pose, desired, actual, &e0);
  Frame moved{actual.p + v * dt, Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix() * actual.R};
  taskError(TaskSpace::Pose, desired, moved, &e1);
  // Position: d e_p / dt = -v exactly. Orientation: e_o = log(R_d R^T) with R' = [w] R gives
  // log(X exp(-[w] dt)) = e_o - Jr^-1(e_o) w dt, with the inverse right Jacobian of SO(3)
  //   Jr^-1(e) = I + [e]/2 + (1/th^2 - (1 + cos th) / (2 th sin th)) [e]^2,  th = |e|.
  const Eigen::Vector3d eo = e0.tail<3>();
  const double th = eo.norm();
  Eigen::Matrix3d E;
  E << 0, -eo.z(), eo.y(), eo.z(), 0, -eo.x(), -eo.y(), eo.x(), 0;
  const Eigen::Matrix3d Jr_inv =
      Eigen::Matrix3d::Identity() + 0.5 * E + (1 / (th * th) - (1 + std::cos(th)) / (2 * th * std::sin(th))) * E * E;
  Eigen::Matrix<double, 6, 1> predicted;
  predicted << -v, -Jr_inv * w;
  // Forward difference with dt = 1e-6: truncation ~ dt |w|^2 ~ 1e-7, rounding ~ 1e-10 / dt.
  EXPECT_LT(((e1 - e0) / dt - predicted).norm(), 1e-5);
  // Near zero error Jr^-1 -> I, so the error dynamics become e' = sigma_d_dot - J zeta.
  EXPECT_GT(th, 0.05);
}

TEST(TaskSpace, ParseNames) {
  TaskSpace s;
  EXPECT_TRUE(parseChoice("planar", &s));
  EXPECT_EQ(s, TaskSpace::Planar);
  EXPECT_FALSE(parseChoice("joint", &s));
}

}  // namespace
}  // namespace vmsim
