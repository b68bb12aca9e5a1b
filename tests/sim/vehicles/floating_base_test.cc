// The floating base (sim/vehicles/floating_base.h) on the shipped UVMS model (mjcf/uvms.xml).
#include "sim/vehicles/floating_base.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"
#include "sim/vehicles/buoyancy.h"
#include "tests/sim/vehicle_test_support.h"

namespace vmsim {
namespace {

using testing::shippedConfig;

// A generic state: the vehicle rolled, pitched, yawed and displaced, the arm bent.
const std::vector<std::string> kGenericState = {"vehicle.eta0=[0.4, -0.3, 0.2, 0.25, -0.35, 0.8]",
                                                "model.q0=[0.3, 0.7, -1.1, 0.5, 0.4]"};

TEST(FloatingBase, ZetaIsBodyTwistFirstThenTheArm) {
  Plant plant(shippedConfig("uvms_kinematic.yaml"));
  const std::vector<std::string> expected = {
      "u", "v", "w", "p", "q", "r", "arm_yaw", "arm_shoulder", "arm_elbow", "arm_wrist_pitch", "arm_wrist_roll"};
  EXPECT_EQ(plant.dofNames(), expected);
  EXPECT_EQ(plant.nnu(), 6);
  EXPECT_EQ(plant.armDof(), 5);
}

// Every column of J over zeta = [u v w p q r | arm] equals the central finite difference
// of the end-effector pose when the plant integrates that unit quasi-velocity for +-h with
// its own motion model (exact SE(3) for nu). O(h^2) truncation with h = 1e-6 plus rounding
// ~1e-16/h: 1e-7 is ~100x above both.
TEST(FloatingBase, JacobianColumnsEqualFiniteDifferencesOfTheMotionModel) {
  Plant plant(shippedConfig("uvms_kinematic.yaml", kGenericState));
  testing::expectJacobianEqualsFiniteDifferences(&plant, 1e-6, 1e-7);
}

// Independent check against MuJoCo's own Jacobian w.r.t. qvel: the free joint's qvel is
// [world linear velocity of the origin; body angular velocity], so for nu = [v_b; w_b]:
// qvel_lin = R v_b, qvel_ang = w_b, i.e. J_nu = [J_qvel_lin R, J_qvel_ang]. Same
// kinematics, different algebra: agreement to rounding (1e-12).
TEST(FloatingBase, VehicleColumnsAgreeWithMujocoJacobianThroughTheFreeJointConvention) {
  Plant plant(shippedConfig("uvms_kinematic.yaml", kGenericState));
  plant.refreshKinematics();
  Matrix6Xd J;
  plant.jacobian(&J);
  const Eigen::MatrixXd J_qvel = testing::mujocoSiteJacobian(plant);
  const int a = plant.vehicle()->freeDofAdr();
  const Eigen::Matrix3d R = plant.vehicle()->rotation(plant.data());
  Eigen::Matrix<double, 6, 6> J_mj;
  J_mj.leftCols<3>() = J_qvel.middleCols<3>(a) * R;
  J_mj.rightCols<3>() = J_qvel.middleCols<3>(a + 3);
  EXPECT_NEAR((J.leftCols<6>() - J_mj).norm(), 0.0, 1e-12);
}

// Measured nu reads the free joint's qvel back into the body frame: qvel = [R v_b; w_b].
TEST(FloatingBase, MeasuredNuInvertsTheFreeJointVelocityConvention) {
  Plant plant(shippedConfig("uvms_kinematic.yaml", kGenericState));
  const Vehicle* veh = plant.vehicle();
  const Eigen::Matrix3d R = veh->rotation(plant.data());
  const Eigen::Vector3d v_b(0.3, -0.1, 0.2), w_b(0.05, -0.2, 0.4);
  const Eigen::Vector3d v_w = R * v_b;
  for (int k = 0; k < 3; ++k) {
    plant.data()->qvel[veh->freeDofAdr() + k] = v_w[k];
    plant.data()->qvel[veh->freeDofAdr() + 3 + k] = w_b[k];
  }
  Vector6d nu;
  veh->measuredNu(plant.data(), nu);
  EXPECT_NEAR((nu.head<3>() - v_b).norm(), 0.0, 1e-14);
  EXPECT_NEAR((nu.tail<3>() - w_b).norm(), 0.0, 1e-14);
}

// The thrusters are site actuators at the vehicle origin: surge pushes along the body x
// axis whatever the attitude (world force R [F 0 0] on the free joint's linear dofs) and
// yaw twists about the body z axis (body torque [0 0 T] on its angular dofs).
TEST(FloatingBase, ThrustersApplyABodyFrameWrench) {
  Plant plant(shippedConfig("uvms_dynamic.yaml", kGenericState));
  const auto* fb = static_cast<const FloatingBase*>(plant.vehicle());
  const mjModel* m = plant.model();
  mjData* d = plant.data();
  const int a = fb->freeDofAdr();
  const Eigen::Matrix3d R = fb->rotation(d);
  d->ctrl[fb->thrusters()[0].actuator] = 100.0;  // surge [N]
  d->ctrl[fb->thrusters()[5].actuator] = 50.0;   // yaw [N m]
  mj_forward(m, d);
  const Eigen::Vector3d f(d->qfrc_actuator[a], d->qfrc_actuator[a + 1], d->qfrc_actuator[a + 2]);
  const Eigen::Vector3d t(d->qfrc_actuator[a + 3], d->qfrc_actuator[a + 4], d->qfrc_actuator[a + 5]);
  EXPECT_NEAR((f - R * Eigen::Vector3d(100, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((t - Eigen::Vector3d(0, 0, 50)).norm(), 0.0, 1e-9);
}

// Kinematic mode: a constant body twist for 1 s moves the vehicle exactly as the SE(3)
// exponential says, in one control period or in a hundred (no integration drift).
TEST(FloatingBase, KinematicIntegrationIsTheExactExponential) {
  Plant a(shippedConfig("uvms_kinematic.yaml", kGenericState)), b(shippedConfig("uvms_kinematic.yaml", kGenericState));
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(a.nzeta());
  zeta.head<6>() << 0.3, -0.2, 0.1, 0.4, -0.3, 0.6;
  a.integrateKinematic(zeta, 1.0);
  for (int k = 0; k < 100; ++k) b.integrateKinematic(zeta, 0.01);
  const Vector6d ea = a.vehicle()->pose(a.data()), eb = b.vehicle()->pose(b.data());
  EXPECT_NEAR((ea - eb).norm(), 0.0, 1e-12);
  EXPECT_GT((ea.head<3>() - Eigen::Vector3d(0.4, -0.3, 0.2)).norm(), 0.2);  // it did move
}

}  // namespace
}  // namespace vmsim
