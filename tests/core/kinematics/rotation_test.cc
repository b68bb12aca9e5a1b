#include "core/kinematics/rotation.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(RotationVector, RecoversAxisTimesAngle) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  for (double angle : {0.0, 1e-9, 0.3, 2.0, M_PI - 1e-6}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((rotationVector(R) - angle * axis).norm(), 1e-9) << angle;
  }
}

TEST(RotationVector, AngleStaysInZeroToPi) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((rotationVector(R) - Eigen::Vector3d(0, 0, -0.5 * M_PI)).norm(), 1e-12);
}

TEST(OrientationError, IsRotationFromActualToDesiredInWorldFrame) {
  const Eigen::Matrix3d R = rotationFromRpy(0.2, -0.4, 1.0);
  const Eigen::Vector3d w(0.01, -0.02, 0.03);  // a small world-frame rotation
  const Eigen::Matrix3d Rd = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * R;
  EXPECT_LT((orientationError(Rd, R) - w).norm(), 1e-12);
  EXPECT_LT(orientationError(R, R).norm(), 1e-12);
}

TEST(RotationFromRpy, IsZyxComposition) {
  const Eigen::Matrix3d R = rotationFromRpy(M_PI, 0, 0);
  EXPECT_TRUE(R.isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12));
  const Eigen::Matrix3d Rz = rotationFromRpy(0, 0, M_PI / 2);
  EXPECT_TRUE((Rz * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

}  // namespace
}  // namespace vmsim
