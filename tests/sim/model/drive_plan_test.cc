#include "sim/model/drive_plan.h"

#include <gtest/gtest.h>

#include "core/config/config_schema.h"
#include "sim/model/kinematic_chain.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

struct Arm {
  LoadedModel lm;
  std::vector<int> chain;
};

Arm menagerieArm() {
  Arm a{loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm)), {}};
  a.chain = chainJoints(a.lm.model.get(), 0, mj_name2id(a.lm.model.get(), mjOBJ_BODY, "hand"));
  return a;
}

TEST(DrivePlan, AutoUsesOnePositionServoPerJointAndHoldsTheGripper) {
  const Arm a = menagerieArm();
  const DrivePlan p = planDrive(a.lm.model.get(), a.chain, {}, LowLevelDrive::Auto, "c.yaml");
  EXPECT_TRUE(p.use_actuators);
  EXPECT_STREQ(p.used(), "actuators");
  EXPECT_EQ(p.joint_actuator, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(p.joint_kind[2], ActuatorKind::Position);
  EXPECT_TRUE(p.disabled.empty());
  EXPECT_EQ(p.held, (std::vector<int>{4}));
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("gripper"), std::string::npos);
}

TEST(DrivePlan, TorqueSwitchesTheServosOffAndSaysSo) {
  Arm a = menagerieArm();
  const DrivePlan p = planDrive(a.lm.model.get(), a.chain, {}, LowLevelDrive::Torque, "c.yaml");
  EXPECT_FALSE(p.use_actuators);
  EXPECT_EQ(p.disabled, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("a1, a2, a3, a4"), std::string::npos) << p.warnings[0];
  // Disabled servos exert no force, whatever their ctrl.
  mjModel* m = a.lm.model.get();
  disableActuators(m, p.disabled);
  mjData* d = mj_makeData(m);
  d->qpos[1] = 1.0;
  d->ctrl[1] = 2.0;
  mj_forward(m, d);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d->actuator_force[i], 0.0);
  mj_deleteData(d);
}

TEST(DrivePlan, AutoFallsBackToTorqueWhenAJointHasNoActuator) {
  Arm a = menagerieArm();
  std::vector<int> chain = a.chain;
  chain.push_back(mj_name2id(a.lm.model.get(), mjOBJ_JOINT, "finger_left"));
  const DrivePlan p = planDrive(a.lm.model.get(), chain, {}, LowLevelDrive::Auto, "c.yaml");
  EXPECT_FALSE(p.use_actuators);
  EXPECT_NE(p.why_torque.find("'finger_left' has no actuator"), std::string::npos) << p.why_torque;
  EXPECT_EQ(p.disabled.size(), 4u);
  try {
    planDrive(a.lm.model.get(), chain, {}, LowLevelDrive::Actuators, "c.yaml: key 'low_level.drive'");
    FAIL() << "actuators on a joint without one must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml: key 'low_level.drive'"), std::string::npos) << e.what();
  }
}

TEST(DrivePlan, VehicleActuatorsAreNeitherUsedNorHeld) {
  Arm a = menagerieArm();
  const DrivePlan p = planDrive(a.lm.model.get(), a.chain, {4}, LowLevelDrive::Auto, "c.yaml");
  EXPECT_TRUE(p.held.empty());
  EXPECT_TRUE(p.warnings.empty());
}

}  // namespace
}  // namespace vmsim
