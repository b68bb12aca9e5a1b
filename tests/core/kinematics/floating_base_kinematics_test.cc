#include "core/kinematics/floating_base_kinematics.h"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"

namespace vmsim {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

Eigen::Vector3d randomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

// Each column equals the central finite difference of the pose of a point carried by the
// vehicle, moved by the exact SE(3) integration of a unit body twist for +-h. Central
// differences of a smooth map: error O(h^2) ~ 1e-10 for h = 1e-5; rounding ~1e-16 / h.
TEST(FloatingBaseKinematics, ColumnsEqualFiniteDifferencesOfBodyTwistMotion) {
  std::mt19937 rng(3);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R0 = randomRotation(rng);
    const Eigen::Vector3d p0 = randomVector(rng, 2.0);
    const Eigen::Vector3d r_body = randomVector(rng, 1.5);  // the point in the vehicle frame
    const Matrix6d J = floatingBaseColumns(R0, p0, p0 + R0 * r_body);
    for (int i = 0; i < 6; ++i) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
      (i < 3 ? v : w)[i % 3] = 1.0;
      Eigen::Matrix3d Rp = R0, Rm = R0;
      Eigen::Vector3d pp = p0, pm = p0;
      integrateBodyTwist(v, w, h, &Rp, &pp);
      integrateBodyTwist(v, w, -h, &Rm, &pm);
      const Eigen::Vector3d lin = ((pp + Rp * r_body) - (pm + Rm * r_body)) / (2 * h);
      const Eigen::Vector3d ang = rotationVector(Rp * Rm.transpose()) / (2 * h);
      EXPECT_NEAR((lin - J.col(i).head<3>()).norm(), 0.0, 1e-8) << "trial " << trial << " column " << i;
      EXPECT_NEAR((ang - J.col(i).tail<3>()).norm(), 0.0, 1e-8) << "trial " << trial << " column " << i;
    }
  }
}

// A constant body twist with v_b = [V, 0, 0], w_b = [0, 0, W] from the identity is a circle
// of radius V/W about (0, V/W, 0): closed form p(t) = (V/W)(sin Wt, 1 - cos Wt, 0).
TEST(FloatingBaseKinematics, IntegrationFollowsTheClosedFormCircle) {
  const double V = 0.7, W = 0.9, t = 2.3;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  integrateBodyTwist(Eigen::Vector3d(V, 0, 0), Eigen::Vector3d(0, 0, W), t, &R, &p);
  const double rho = V / W;
  EXPECT_NEAR((p - Eigen::Vector3d(rho * std::sin(W * t), rho * (1 - std::cos(W * t)), 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((R - rotationFromRpy(0, 0, W * t)).norm(), 0.0, 1e-12);
}

// exp(a xi) exp(b xi) = exp((a + b) xi): one step of 1 s equals 1000 steps of 1 ms to
// rounding (each step is exact, so no discretisation error accumulates).
TEST(FloatingBaseKinematics, IntegrationIsExactUnderSubdivision) {
  std::mt19937 rng(11);
  const Eigen::Vector3d v = randomVector(rng, 1.0), w = randomVector(rng, 1.0);
  Eigen::Matrix3d R1 = randomRotation(rng), R2 = R1;
  Eigen::Vector3d p1 = randomVector(rng, 1.0), p2 = p1;
  integrateBodyTwist(v, w, 1.0, &R1, &p1);
  for (int k = 0; k < 1000; ++k) integrateBodyTwist(v, w, 1e-3, &R2, &p2);
  EXPECT_NEAR((p1 - p2).norm(), 0.0, 1e-11);
  EXPECT_NEAR((R1 - R2).norm(), 0.0, 1e-11);
}

// The small-angle series and the closed form agree where they meet (theta = 1e-4), and the
// twist with w = 0 is a straight line p + R v t.
TEST(FloatingBaseKinematics, SmallRotationBranchIsContinuous) {
  const Eigen::Vector3d v(0.3, -0.2, 0.5);
  for (double wz : {0.0, 0.99e-4, 1.01e-4}) {
    Eigen::Matrix3d R = rotationFromRpy(0.3, 0.2, 0.1);
    Eigen::Vector3d p(1, 2, 3);
    const Eigen::Matrix3d R0 = R;
    integrateBodyTwist(v, Eigen::Vector3d(0, 0, wz), 1.0, &R, &p);
    // p - p0 = R0 V(phi) v: with |phi| <= 1e-4 it differs from R0 v by <= |phi| |v| / 2.
    EXPECT_NEAR((p - Eigen::Vector3d(1, 2, 3) - R0 * v).norm(), 0.0, 0.5 * wz * v.norm() + 1e-14);
  }
}

TEST(FloatingBaseKinematics, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 0.5), b(0.3, 0.7, -1.1);
  EXPECT_NEAR((skew(a) * b - a.cross(b)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace vmsim
