// The heading task's Jacobian against finite differences of headingOf along the hull's
// exact motion (tilted floating base), and psi_dot = omega on the wheeled base.
#include "core/tasks/vehicle_heading_task.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/kinematics/floating_base_kinematics.h"
#include "core/kinematics/rotation.h"
#include "core/kinematics/unicycle.h"
#include "core/kinematics/vehicle_pose.h"
#include "tests/core/tasks/task_test_support.h"

namespace vmsim {
namespace {

TEST(VehicleHeadingTask, JacobianIsTheRateOfTheProjectedHeadingOfATiltedHull) {
  TaskModel m;
  m.nzeta = 7;
  m.nnu = 6;
  m.floating = true;
  const Eigen::Matrix3d R = rotationFromRpy(0.5, 0.6, -2.8);
  Matrix6Xd J(6, 7);
  J.leftCols(6) = floatingBaseColumns(R, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, 0.1, -0.2));
  J.col(6) << 0.1, 0.2, 0.3, 0.0, 1.0, 0.0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  TaskInputs in;
  in.ee_jacobian = &J;
  in.q_arm = &q;
  in.vehicle_R = R;
  VehicleHeadingTask t(m, 3.0, Eigen::VectorXd::Ones(1));
  t.update(in);
  EXPECT_NEAR(t.error()[0], std::remainder(3.0 - headingOf(R), 2 * M_PI), 1e-15);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd zeta = test::gaussianVector(&rng, 7);
    const Eigen::Vector3d w_b = zeta.segment<3>(3);
    auto moved = [&](double h) { return Eigen::Matrix3d(R * Eigen::AngleAxisd(h * w_b.norm(), w_b.normalized())); };
    const double h = 1e-6;
    const double fd = (headingOf(moved(h)) - headingOf(moved(-h))) / (2 * h);
    EXPECT_NEAR((t.jacobian() * zeta)[0], fd, 1e-7);
  }
}

TEST(VehicleHeadingTask, OnTheWheeledBaseTheHeadingRateIsOmega) {
  TaskModel m;
  m.nzeta = 4;
  m.nnu = 2;
  Matrix6Xd J = Matrix6Xd::Zero(6, 4);
  J.leftCols(2) = unicycleColumns(0.7, Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1.3, 1.2, 0.5));
  J.col(2) << 0, 0, 1, 0, 0, 0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  TaskInputs in;
  in.ee_jacobian = &J;
  in.q_arm = &q;
  in.vehicle_R = rotationFromRpy(0, 0, 0.7);
  VehicleHeadingTask t(m, 0.0, Eigen::VectorXd::Ones(1));
  t.update(in);
  Eigen::RowVectorXd expected = Eigen::RowVectorXd::Zero(4);
  expected[1] = 1.0;  // zeta = [v, omega, q_arm_dot]
  EXPECT_LT((t.jacobian() - expected).norm(), 1e-15);
  EXPECT_NEAR(t.error()[0], -0.7, 1e-15);
}

TEST(VehicleHeadingTask, NeedsAMovingVehicle) {
  TaskModel m;
  m.nzeta = 3;
  EXPECT_THROW(VehicleHeadingTask(m, 0.0, Eigen::VectorXd::Ones(1)), std::logic_error);
}

}  // namespace
}  // namespace vmsim
