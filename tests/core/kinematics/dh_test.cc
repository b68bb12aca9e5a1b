#include "core/kinematics/dh.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/config/config.h"

namespace vmsim {
namespace {

// The seeds' DH matrix is the product Trans_z(d) Rot_z(theta) Trans_x(a) Rot_x(alpha).
TEST(DhTransform, EqualsProductOfElementaryTransforms) {
  const double d = 0.3, theta = 0.7, a = -0.25, alpha = 1.1;
  const Eigen::Isometry3d expected = Eigen::Translation3d(0, 0, d) *
                                     Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
                                     Eigen::Translation3d(a, 0, 0) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(dhTransform(d, theta, a, alpha).matrix().isApprox(expected.matrix(), 1e-14));
}

TEST(DhChain, PlanarTwoLinkForwardKinematicsIsClosedForm) {
  const double a1 = 1.0, a2 = 0.75, t1 = 0.4, t2 = -1.3;
  DhChain chain({{JointType::Revolute, 0, a1, 0, 0, ""}, {JointType::Revolute, 0, a2, 0, 0, ""}});
  const Eigen::Vector3d p = chain.forward(Eigen::Vector2d(t1, t2)).translation();
  EXPECT_NEAR(p.x(), a1 * std::cos(t1) + a2 * std::cos(t1 + t2), 1e-14);
  EXPECT_NEAR(p.y(), a1 * std::sin(t1) + a2 * std::sin(t1 + t2), 1e-14);
  EXPECT_NEAR(p.z(), 0.0, 1e-14);
}

TEST(DhChain, PrismaticJointAddsToD) {
  DhChain chain({{JointType::Prismatic, 0.2, 0, 0, 0, "slide"}});
  EXPECT_NEAR(chain.forward(Eigen::VectorXd::Constant(1, 0.5)).translation().z(), 0.7, 1e-15);
  EXPECT_EQ(chain.jointName(0), "slide");
}

TEST(DhChain, FramesHoldBaseEveryJointFrameAndTool) {
  const Eigen::Isometry3d base(Eigen::Translation3d(1, 2, 3));
  const Eigen::Isometry3d tool(Eigen::Translation3d(0, 0, 0.1));
  DhChain chain({{JointType::Revolute, 0, 1, 0, 0, ""}, {JointType::Revolute, 0, 1, 0, 0, ""}}, base, tool);
  const auto T = chain.frames(Eigen::Vector2d::Zero());
  ASSERT_EQ(T.size(), 4u);
  EXPECT_TRUE(T[0].isApprox(base));
  EXPECT_TRUE(T[2].translation().isApprox(Eigen::Vector3d(3, 2, 3)));
  EXPECT_TRUE(T[3].translation().isApprox(Eigen::Vector3d(3, 2, 3.1)));
  EXPECT_EQ(chain.jointName(1), "joint2");
}

TEST(DhChain, WrongSizeOfQIsAnError) {
  DhChain chain({{JointType::Revolute, 0, 1, 0, 0, ""}});
  EXPECT_THROW(chain.frames(Eigen::Vector2d::Zero()), std::logic_error);
  EXPECT_THROW(DhChain({}), std::logic_error);
}

// Craig's modified DH: A = Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d).
TEST(DhTransform, ModifiedEqualsProductOfElementaryTransforms) {
  const double d = 0.3, theta = 0.7, a = -0.25, alpha = 1.1;
  const Eigen::Isometry3d expected = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()) *
                                     Eigen::Translation3d(a, 0, 0) *
                                     Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, d);
  EXPECT_TRUE(modifiedDhTransform(a, alpha, d, theta).matrix().isApprox(expected.matrix(), 1e-14));
}

// Franka's published modified-DH table of the Panda: at q = 0 the flange (Trans_z(0.107)
// beyond frame 7) is at x = a4 + a5 + a7 = 0.0825 - 0.0825 + 0.088, z = d1 + d3 + d5 - d_F
// = 0.333 + 0.316 + 0.384 - 0.107 (frame 7 points down at q = 0).
TEST(DhChain, ModifiedPandaFlangeAtZeroIsFrankasValue) {
  const double h = M_PI / 2;
  std::vector<DhRow> rows = {
      {JointType::Revolute, 0.333, 0, 0, 0, ""},        {JointType::Revolute, 0, 0, -h, 0, ""},
      {JointType::Revolute, 0.316, 0, h, 0, ""},        {JointType::Revolute, 0, 0.0825, h, 0, ""},
      {JointType::Revolute, 0.384, -0.0825, -h, 0, ""}, {JointType::Revolute, 0, 0, h, 0, ""},
      {JointType::Revolute, 0, 0.088, h, 0, ""}};
  const DhChain panda(rows, Eigen::Isometry3d::Identity(), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.107)),
                      DhConvention::Modified);
  const Eigen::Vector3d p = panda.forward(Eigen::VectorXd::Zero(7)).translation();
  EXPECT_LT((p - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12) << p.transpose();
  EXPECT_EQ(panda.jointFrameIndex(0), 1);
}

// Modified DH with zero twists and offsets along z is the same arm as standard DH written
// with the lengths shifted one row: a planar 2-link arm both ways.
TEST(DhChain, ModifiedAndStandardDescribeTheSamePlanarArm) {
  const DhChain standard({{JointType::Revolute, 0, 1.0, 0, 0, ""}, {JointType::Revolute, 0, 0.75, 0, 0, ""}});
  const DhChain modified({{JointType::Revolute, 0, 0, 0, 0, ""}, {JointType::Revolute, 0, 1.0, 0, 0, ""}},
                         Eigen::Isometry3d::Identity(), Eigen::Isometry3d(Eigen::Translation3d(0.75, 0, 0)),
                         DhConvention::Modified);
  const Eigen::Vector2d q(0.4, -1.3);
  EXPECT_TRUE(standard.forward(q).matrix().isApprox(modified.forward(q).matrix(), 1e-14));
}

// The shipped 7-DOF table (mjcf/arm7_dh.yaml) against an independent product-of-exponentials
// forward kinematics of the iiwa-class S-R-S arm: at q = 0 the axes are z, y, z, -y, z, y, z
// through the points at heights 0, 0.34, 0.34, 0.74, 0.74, 1.14, 1.14 m and the flange frame
// is the identity rotation at (0, 0, 1.266):  T(q) = prod_i exp([w_i, -w_i x p_i] q_i) M.
TEST(DhChain, Arm7TableEqualsTheProductOfExponentialsOfTheSrsArm) {
  const std::string path = std::string(VMSIM_SOURCE_DIR) + "/mjcf/arm7_dh.yaml";
  const std::vector<DhRow> rows = parseDhRows(YAML::LoadFile(path)["joints"], path);
  ASSERT_EQ(rows.size(), 7u);
  const DhChain chain(rows);
  const Eigen::Vector3d w[7] = {Eigen::Vector3d::UnitZ(),  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                Eigen::Vector3d::UnitZ()};
  const double h[7] = {0, 0.34, 0.34, 0.74, 0.74, 1.14, 1.14};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = u(rng) * rows[static_cast<size_t>(i)].hi;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 7; ++i) {
      // a rotation by q_i about the axis w_i through (0, 0, h_i)
      const Eigen::Vector3d p(0, 0, h[i]);
      T = T * Eigen::Translation3d(p) * Eigen::AngleAxisd(q[i], w[i]) * Eigen::Translation3d(-p);
    }
    T = T * Eigen::Translation3d(0, 0, 1.266);
    EXPECT_LT((chain.forward(q).matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-12) << q.transpose();
  }
  // the published ranges, in degrees
  const double deg[7] = {170, 120, 170, 120, 170, 120, 175};
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_TRUE(rows[i].limited());
    EXPECT_NEAR(rows[i].hi, deg[i] * M_PI / 180, 1e-15);
    EXPECT_NEAR(rows[i].lo, -deg[i] * M_PI / 180, 1e-15);
  }
}

}  // namespace
}  // namespace vmsim
