// The vehicle tasks' Jacobians against central finite differences of the angles along the
// exact motion of the hull (R(h) = R exp(h [w_b]x) for the floating base's body rate w_b).
#include "core/tasks/vehicle_attitude_task.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/kinematics/floating_base_kinematics.h"
#include "core/kinematics/rotation.h"
#include "core/kinematics/vehicle_pose.h"
#include "tests/core/tasks/task_test_support.h"

namespace vmsim {
namespace {

// zeta = [nu (6, body twist); 2 arm joints]; the ee Jacobian's vehicle columns are the
// floating base's, the arm columns random.
struct FloatingFixture {
  TaskModel model;
  Matrix6Xd J;
  Eigen::Matrix3d R;
  Eigen::VectorXd q;
  explicit FloatingFixture(unsigned seed) {
    std::mt19937 rng(seed);
    model.nzeta = 8;
    model.nnu = 6;
    model.floating = true;
    R = rotationFromRpy(0.3, -0.4, 2.5);
    J.resize(6, 8);
    J.leftCols(6) = floatingBaseColumns(R, Eigen::Vector3d(1, 2, -3), Eigen::Vector3d(1.5, 2.2, -3.4));
    J.rightCols(2) = test::gaussianVector(&rng, 12).reshaped(6, 2);
    q = Eigen::VectorXd::Zero(2);
  }
  TaskInputs inputs(const Eigen::Matrix3d& Rv) const {
    TaskInputs in;
    in.ee_jacobian = &J;
    in.q_arm = &q;
    in.vehicle_R = Rv;
    return in;
  }
  Eigen::Matrix3d moved(const Eigen::VectorXd& zeta, double h) const {
    const Eigen::Vector3d w_b = zeta.segment<3>(3);
    return R * Eigen::AngleAxisd(h * w_b.norm(), w_b.normalized()).toRotationMatrix();
  }
};

TEST(VehicleAttitudeTask, JacobianIsTheRateOfRollPitchYawAlongTheHullsMotion) {
  FloatingFixture f(5);
  VehicleAttitudeTask t(f.model, {0, 1, 2}, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::VectorXd::Ones(1));
  t.update(f.inputs(f.R));
  std::mt19937 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd zeta = test::gaussianVector(&rng, 8);
    const double h = 1e-6;
    const Eigen::Vector3d fd = (rpyFromRotation(f.moved(zeta, h)) - rpyFromRotation(f.moved(zeta, -h))) / (2 * h);
    EXPECT_LT((t.jacobian() * zeta - fd).norm(), 1e-7) << (t.jacobian() * zeta).transpose() << " vs " << fd.transpose();
  }
  EXPECT_TRUE(t.jacobian().rightCols(2).isZero());  // arm joints do not turn the hull
  EXPECT_LT((t.error() - (Eigen::Vector3d(0.1, 0.2, 0.3) - rpyFromRotation(f.R))).norm(), 1e-15);
}

TEST(VehicleAttitudeTask, SelectedAxesAreTheRowsOfTheFullTask) {
  FloatingFixture f(6);
  VehicleAttitudeTask all(f.model, {0, 1, 2}, Eigen::Vector3d::Zero(), Eigen::VectorXd::Ones(1));
  VehicleAttitudeTask rp(f.model, {0, 1}, Eigen::Vector3d::Zero(), Eigen::VectorXd::Ones(1));
  all.update(f.inputs(f.R));
  rp.update(f.inputs(f.R));
  ASSERT_EQ(rp.dimension(), 2);
  EXPECT_EQ(rp.jacobian(), Eigen::MatrixXd(all.jacobian().topRows(2)));
}

TEST(VehicleAttitudeTask, NeedsAFreeFloatingBase) {
  TaskModel m;
  m.nzeta = 4;
  m.nnu = 2;  // wheeled
  EXPECT_THROW(VehicleAttitudeTask(m, {0, 1}, Eigen::Vector3d::Zero(), Eigen::VectorXd::Ones(1)), std::logic_error);
}

TEST(WrapAngle, MapsIntoMinusPiPi) {
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-15);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(0.25), 0.25);
}

}  // namespace
}  // namespace vmsim
