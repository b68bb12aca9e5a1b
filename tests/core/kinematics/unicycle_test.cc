#include "core/kinematics/unicycle.h"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"

namespace vmsim {
namespace {

// With omega != 0 the axle midpoint runs on a circle of radius v/omega around the centre
// c = p + (v/omega) [-sin psi, cos psi]: every pose of the exact integration is on it, at
// the heading psi + omega t, with the velocity tangent (closed form, to rounding).
TEST(Unicycle, ArcStaysOnTheTurningCircle) {
  const UnicyclePose s0{0.5, -0.3, 0.8};
  const double v = 0.6, omega = -0.9, rho = v / omega;
  const Eigen::Vector2d c(s0.x - rho * std::sin(s0.psi), s0.y + rho * std::cos(s0.psi));
  for (double t : {0.1, 1.0, 3.7}) {
    const UnicyclePose s = integrateUnicycle(s0, v, omega, t);
    EXPECT_NEAR((Eigen::Vector2d(s.x, s.y) - c).norm(), std::abs(rho), 1e-12);
    EXPECT_NEAR(s.psi, s0.psi + omega * t, 1e-15);
    // the radius vector is perpendicular to the heading (no lateral velocity)
    EXPECT_NEAR((Eigen::Vector2d(s.x, s.y) - c).dot(Eigen::Vector2d(std::cos(s.psi), std::sin(s.psi))), 0.0, 1e-12);
  }
}

TEST(Unicycle, StraightLineIsTheLimitOfTheArc) {
  const UnicyclePose s0{1, 2, 0.4};
  const UnicyclePose line = integrateUnicycle(s0, 0.5, 0.0, 2.0);
  EXPECT_NEAR(line.x, 1 + 1.0 * std::cos(0.4), 1e-15);
  EXPECT_NEAR(line.y, 2 + 1.0 * std::sin(0.4), 1e-15);
  // omega dt = 2e-10 (series branch) and 2e-4 (closed form): within the arc's sagitta
  // |l| = v dt * omega dt / 2 of the straight line.
  for (double omega : {1e-10, 1e-4}) {
    const UnicyclePose s = integrateUnicycle(s0, 0.5, omega, 2.0);
    EXPECT_NEAR(std::hypot(s.x - line.x, s.y - line.y), 0.0, 1.01 * (1.0 * omega * 2.0 / 2) + 1e-15);
  }
}

// Subdividing an exact integration changes nothing (the arcs compose).
TEST(Unicycle, IntegrationIsExactUnderSubdivision) {
  const UnicyclePose s0{0, 0, -1.2};
  const UnicyclePose one = integrateUnicycle(s0, 0.8, 1.3, 2.0);
  UnicyclePose many = s0;
  for (int k = 0; k < 2000; ++k) many = integrateUnicycle(many, 0.8, 1.3, 1e-3);
  EXPECT_NEAR(one.x, many.x, 1e-11);
  EXPECT_NEAR(one.y, many.y, 1e-11);
  EXPECT_NEAR(one.psi, many.psi, 1e-11);
}

// The (v, omega) columns equal central finite differences of the pose of a point carried by
// the base (planar rigid motion: rotate about z by psi, translate with the axle midpoint).
// O(h^2) error, h = 1e-5 -> tolerance 1e-8.
TEST(Unicycle, ColumnsEqualFiniteDifferencesOfUnicycleMotion) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    const UnicyclePose s0{u(rng), u(rng), u(rng)};
    const double z_axle = 0.1;
    const Eigen::Vector3d r_body(u(rng), u(rng), u(rng));  // point in the base frame (origin at A)
    auto point = [&](const UnicyclePose& s) -> Eigen::Vector3d {
      return Eigen::Vector3d(s.x, s.y, z_axle) + rotationFromRpy(0, 0, s.psi) * r_body;
    };
    const Eigen::Vector3d A(s0.x, s0.y, z_axle);
    const Eigen::Matrix<double, 6, 2> J = unicycleColumns(s0.psi, A, point(s0));
    for (int i = 0; i < 2; ++i) {
      const double v = i == 0 ? 1.0 : 0.0, w = i == 1 ? 1.0 : 0.0;
      const UnicyclePose sp = integrateUnicycle(s0, v, w, h), sm = integrateUnicycle(s0, v, w, -h);
      const Eigen::Vector3d lin = (point(sp) - point(sm)) / (2 * h);
      const Eigen::Vector3d ang(0, 0, (sp.psi - sm.psi) / (2 * h));
      EXPECT_NEAR((lin - J.col(i).head<3>()).norm(), 0.0, 1e-8) << "column " << i;
      EXPECT_NEAR((ang - J.col(i).tail<3>()).norm(), 0.0, 1e-8) << "column " << i;
    }
  }
}

// omega_L,R = (v -/+ omega b/2) / r, and its inverse. r = 0.1 m, b = 0.5 m, v = 1 m/s,
// omega = 2 rad/s: (1 -/+ 0.5) / 0.1 = 5, 15 rad/s.
TEST(Unicycle, WheelSpeedsMatchTheDifferentialDriveFormula) {
  const WheelSpeeds w = wheelSpeedsFor(1.0, 2.0, 0.1, 0.5);
  EXPECT_DOUBLE_EQ(w.left, 5.0);
  EXPECT_DOUBLE_EQ(w.right, 15.0);
  const Eigen::Vector2d back = unicycleFromWheelSpeeds(w, 0.1, 0.5);
  EXPECT_NEAR(back.x(), 1.0, 1e-14);
  EXPECT_NEAR(back.y(), 2.0, 1e-14);
}

}  // namespace
}  // namespace vmsim
