// Actuator kinds from MuJoCo's gain/bias parameters, and the ctrl formulas checked against
// MuJoCo's own actuator forces.
#include "sim/model/actuator_inventory.h"

#include <gtest/gtest.h>

#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

const char* kServos = R"(<mujoco>
  <worldbody>
    <body><joint name="a" range="-3 3" limited="true"/><geom size=".1"/>
      <body pos="0 0 .3"><joint name="b" type="slide"/><geom size=".1"/>
        <body pos="0 0 .3"><joint name="c"/><geom size=".1"/>
          <body pos="0 0 .3"><joint name="d"/><geom size=".1"/></body></body></body></body>
  </worldbody>
  <actuator>
    <position name="pos" joint="a" kp="40" gear="2"/>
    <velocity name="vel" joint="b" kv="7" gear="0.5"/>
    <motor name="mot" joint="c" gear="3"/>
    <general name="aff" joint="d" gainprm="5" biastype="affine" biasprm="1 -10 -2"/>
    <general name="int" joint="d" dyntype="integrator" biastype="affine" gainprm="1" biasprm="0 -1 0"/>
  </actuator>
</mujoco>)";

TEST(ActuatorInventory, KindsAndJointsOfPositionVelocityMotorGeneralAndIntegrator) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("servos.xml", kServos));
  const std::vector<ActuatorInfo> inv = actuatorInventory(lm.model.get());
  ASSERT_EQ(inv.size(), 5u);
  EXPECT_EQ(inv[0].kind, ActuatorKind::Position);
  EXPECT_EQ(inv[1].kind, ActuatorKind::Velocity);
  EXPECT_EQ(inv[2].kind, ActuatorKind::Motor);
  EXPECT_EQ(inv[3].kind, ActuatorKind::Position);  // general, affine bias with a spring
  EXPECT_EQ(inv[4].kind, ActuatorKind::Other);
  EXPECT_EQ(inv[1].joint, 1);
  EXPECT_EQ(inv[2].target, "joint 'c'");
  EXPECT_EQ(inv[0].gear, 2);
}

TEST(ActuatorInventory, TendonActuatorOfTheGripperIsOther) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  const std::vector<ActuatorInfo> inv = actuatorInventory(lm.model.get());
  ASSERT_EQ(inv.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(inv[static_cast<size_t>(i)].kind, ActuatorKind::Position) << i;
  EXPECT_EQ(inv[4].kind, ActuatorKind::Other);
  EXPECT_EQ(inv[4].joint, -1);
  EXPECT_EQ(inv[4].target, "tendon 'grip'");
}

// positionCtrl(q) puts the servo's spring at rest at q; velocityCtrl(qdot) gives zero force
// at qdot; motorCtrl(tau) gives the joint torque tau: MuJoCo's own forces say so.
TEST(ActuatorInventory, CtrlFormulasAgreeWithMujocosForces) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("servos.xml", kServos));
  const mjModel* m = lm.model.get();
  mjData* d = mj_makeData(m);
  d->qpos[0] = 0.7;
  d->qpos[3] = -0.4;
  d->qvel[1] = 0.9;
  d->ctrl[0] = positionCtrl(m, 0, 0.7);
  d->ctrl[1] = velocityCtrl(m, 1, 0.9);
  d->ctrl[2] = motorCtrl(m, 2, 4.5);
  d->ctrl[3] = positionCtrl(m, 3, -0.4);
  mj_forward(m, d);
  EXPECT_NEAR(d->actuator_force[0], 0, 1e-12);
  EXPECT_NEAR(d->actuator_force[1], 0, 1e-12);
  EXPECT_NEAR(d->qfrc_actuator[2], 4.5, 1e-12);
  EXPECT_NEAR(d->actuator_force[3], 0, 1e-12);
  EXPECT_NEAR(d->ctrl[0], 1.4, 1e-12);  // position: ctrl in actuator length = gear q
  mj_deleteData(d);
}

// With a velocity term the servo's spring and damping cancel at (q, qdot): zero force while
// moving, where ctrl = q alone would leave the damping force -kv qdot (the lag).
TEST(ActuatorInventory, PositionCtrlWithVelocityCancelsTheDamping) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("servos.xml", kServos));
  const mjModel* m = lm.model.get();
  mjData* d = mj_makeData(m);
  d->qpos[3] = 0.3;
  d->qvel[3] = -0.8;
  d->ctrl[3] = positionCtrl(m, 3, 0.3, -0.8);
  mj_forward(m, d);
  EXPECT_NEAR(d->actuator_force[3], 0, 1e-12);
  EXPECT_NEAR(positionForCtrl(m, 3, d->ctrl[3], -0.8), 0.3, 1e-12);
  d->ctrl[3] = positionCtrl(m, 3, 0.3);
  mj_forward(m, d);
  EXPECT_NEAR(d->actuator_force[3], -2.0 * -0.8, 1e-12);  // the damping bias2 qdot alone
  mj_deleteData(d);
}

}  // namespace
}  // namespace vmsim
