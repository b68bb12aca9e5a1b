// Dynamic mode with the model's own actuators (sim/drives/arm_drive.h): Menagerie-style arms and
// the library arms load unmodified and run in both modes; driven by their position servos
// the tracking error stays within 2x the kinematic run's (the ideal velocity-controlled arm),
// and the torque drive switches the servos off instead of fighting them.
#include "sim/drives/arm_drive.h"

#include <gtest/gtest.h>

#include "sim/experiment.h"
#include "tests/sim/model/model_test_support.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;

// A circle of radius 0.05 m in a horizontal plane whose phase-0 point is 2 cm from the end
// effector's initial position: the same start transient in both modes.
std::vector<std::string> circleNear(const Config& c) {
  const Plant plant(c);
  const Eigen::Vector3d p = plant.endEffector().p;
  char point[160];
  std::snprintf(point, sizeof(point), "target.point=[%.6f, %.6f, %.6f]", p.x() - 0.05 + 0.02, p.y(), p.z());
  return {point,           "target.radius=0.05", "target.period=2", "target.path=circle", "task.space=position",
          "sim.duration=3"};
}

RunResult runIn(const std::string& yaml, const std::string& mode, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets = circleNear(inlineConfig(yaml));
  sets.push_back("sim.mode=" + mode);
  sets.insert(sets.end(), extra.begin(), extra.end());
  return runExperiment(inlineConfig(yaml, sets), RunOptions{});
}

void expectServosTrackAsWellAsKinematic(const std::string& yaml, const std::string& name) {
  const RunResult kin = runIn(yaml, "kinematic");
  const RunResult dyn = runIn(yaml, "dynamic");
  ASSERT_EQ(kin.status, RunStatus::Ok) << name << ": " << kin.reason;
  ASSERT_EQ(dyn.status, RunStatus::Ok) << name << ": " << dyn.reason;
  EXPECT_EQ(dyn.model.drive_used, "actuators") << name;
  EXPECT_LE(dyn.metrics.rms_position_error, 2.0 * kin.metrics.rms_position_error)
      << name << ": dynamic " << dyn.metrics.rms_position_error << " m vs kinematic " << kin.metrics.rms_position_error
      << " m";
  std::printf("%s: rms position error kinematic %.3f mm, dynamic with its servos %.3f mm (final %.3f / %.3f mm)\n",
              name.c_str(), 1e3 * kin.metrics.rms_position_error, 1e3 * dyn.metrics.rms_position_error,
              1e3 * kin.metrics.final_position_error, 1e3 * dyn.metrics.final_position_error);
  // The 2 cm start offset is gone: what remains is the servos' tracking of the moving circle.
  EXPECT_LT(dyn.metrics.final_position_error, 5e-3) << name;
}

TEST(ArmDrive, MenagerieStyleArmServosTrackWithinTwiceTheKinematicError) {
  const std::string path = testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm);
  expectServosTrackAsWellAsKinematic("model:\n  mjcf: " + path + "\n  site: grasp\n", "menagerie-style arm");
}

TEST(ArmDrive, PandaServosTrackWithinTwiceTheKinematicError) {
  expectServosTrackAsWellAsKinematic("model:\n  mjcf: ../mjcf/panda.xml\n  site: tcp\n", "panda");
}

TEST(ArmDrive, Ur5eServosTrackWithinTwiceTheKinematicError) {
  expectServosTrackAsWellAsKinematic("model:\n  mjcf: ../mjcf/ur5e.xml\n  site: flange\n", "ur5e");
}

// drive: torque runs vmsim's loop and switches the Panda's servos off (else they would pull
// the arm back to their ctrl): it tracks, and the summary names what was switched off.
TEST(ArmDrive, TorqueDriveSwitchesTheServosOffAndTracks) {
  const RunResult r = runIn("model:\n  mjcf: ../mjcf/panda.xml\n  site: tcp\n", "dynamic", {"low_level.drive=torque"});
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  EXPECT_EQ(r.model.drive_used, "torque");
  EXPECT_EQ(r.model.switched_off.size(), 7u);
  EXPECT_EQ(r.model.held, (std::vector<std::string>{"gripper"}));
  EXPECT_LT(r.metrics.final_position_error, 2e-3);
}

// A model without actuators runs the torque loop under auto, and `actuators` is refused.
TEST(ArmDrive, ArmWithoutActuatorsUsesTheTorqueLoopAndRefusesActuators) {
  const RunResult r = runIn("model:\n  mjcf: ../mjcf/arm6.xml\n  q0: [0, -0.3, -2.0, 0, -0.8, 0]\n", "dynamic");
  EXPECT_EQ(r.model.drive_used, "torque");
  EXPECT_THROW(runIn("model:\n  mjcf: ../mjcf/arm6.xml\n", "dynamic", {"low_level.drive=actuators"}), ConfigError);
}

// The position reference is clamped to the joint range: commanding joint 4 of the Panda
// towards its upper limit (-0.0698 rad) for long leaves its servo's ctrl at the limit.
TEST(ArmDrive, PositionReferenceStaysInsideTheJointRange) {
  const Config c = inlineConfig("model:\n  mjcf: ../mjcf/panda.xml\n  site: tcp\nsim:\n  mode: dynamic\n");
  Plant plant(c);
  ArmDrive drive(c.low_level, &plant, planDrive(plant.model(), plant.armJointIds(), {}, LowLevelDrive::Auto, "c"));
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(7);
  cmd[3] = 2.0;  // rad/s, for 2 s from -1.5708: 2.4 rad beyond the limit
  for (int k = 0; k < 1000; ++k) {
    mj_step1(plant.model(), plant.data());
    drive.apply(&plant, cmd, 0.002);
    mj_step2(plant.model(), plant.data());
  }
  EXPECT_DOUBLE_EQ(plant.data()->ctrl[3], -0.0698);
  EXPECT_NEAR(plant.armPositions()[3], -0.0698, 0.02);
}

}  // namespace
}  // namespace vmsim
