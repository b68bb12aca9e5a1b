#include "core/kinematics/vehicle_pose.h"

#include <random>

#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"

namespace vmsim {
namespace {

// rpyFromRotation inverts rotationFromRpy (R = Rz(yaw) Ry(pitch) Rx(roll)) away from the
// gimbal lock; both are closed-form, so agreement is to rounding (1e-12 rad).
TEST(VehiclePose, RpyInvertsRotationFromRpyOnRandomAngles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> a(-3.1, 3.1), b(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d rpy(a(rng), b(rng), a(rng));
    const Eigen::Vector3d back = rpyFromRotation(rotationFromRpy(rpy.x(), rpy.y(), rpy.z()));
    EXPECT_NEAR((back - rpy).norm(), 0.0, 1e-12) << rpy.transpose();
  }
}

// At pitch = pi/2 only yaw - roll is defined: the extracted angles must rebuild the same R.
TEST(VehiclePose, GimbalLockStillRebuildsTheRotation) {
  const Eigen::Matrix3d R = rotationFromRpy(0.4, M_PI / 2, 1.1);
  const Eigen::Vector3d rpy = rpyFromRotation(R);
  EXPECT_DOUBLE_EQ(rpy.x(), 0.0);
  EXPECT_NEAR((rotationFromRpy(rpy.x(), rpy.y(), rpy.z()) - R).norm(), 0.0, 1e-9);
}

TEST(VehiclePose, EtaStacksPositionAndRpy) {
  const Vector6d eta = vehiclePose(Eigen::Vector3d(1, 2, 3), rotationFromRpy(0.1, -0.2, 0.3));
  EXPECT_NEAR((eta - (Vector6d() << 1, 2, 3, 0.1, -0.2, 0.3).finished()).norm(), 0.0, 1e-12);
}

// The heading is the yaw of the forward axis; a small pitch does not change it.
TEST(VehiclePose, HeadingIgnoresPitchAndRoll) {
  EXPECT_NEAR(headingOf(rotationFromRpy(0.05, -0.08, 2.0)), 2.0, 1e-12);
  EXPECT_NEAR(headingOf(rotationFromRpy(0, 0, -3.0)), -3.0, 1e-12);
}

}  // namespace
}  // namespace vmsim
