// Building the controller from a config (sim/controller_setup.h): per-DOF lists over zeta, with
// and without the vehicle locked, and the error that names the DOFs.
#include "sim/controller_setup.h"

#include <gtest/gtest.h>

#include "vehicle_test_support.h"

namespace vmsim {
namespace {

using testing::shippedConfig;

// uvms_kinematic.yaml lists 11 weights and speed limits: [u v w p q r | 5 arm joints].
TEST(ControllerSetup, PerDofListsAreOverZeta) {
  const Config c = shippedConfig("uvms_kinematic.yaml");
  const Plant plant(c);
  const RateControllerSettings s = controllerSettings(c, plant);
  ASSERT_EQ(s.solver.weights.size(), 11);
  EXPECT_EQ(s.solver.weights[3], 50.0);  // p
  EXPECT_EQ(s.solver.weights[6], 1.0);   // arm_yaw
  ASSERT_EQ(s.speed_limit.size(), 11);
  EXPECT_EQ(s.speed_limit[0], 0.6);      // u [m/s]
}

// Locked, zeta is the arm only: a list written for the free vehicle loses its first nnu
// entries; a list already sized for the arm is taken as it is.
TEST(ControllerSetup, LockingDropsTheVehicleEntriesOfAFullLengthList) {
  const Config c = shippedConfig("uvms_kinematic.yaml", {"vehicle.lock=true"});
  const Plant plant(c);
  ASSERT_EQ(plant.nzeta(), 5);
  const RateControllerSettings s = controllerSettings(c, plant);
  EXPECT_EQ(s.solver.weights, Eigen::VectorXd::Ones(5));
  EXPECT_EQ(s.speed_limit, Eigen::VectorXd::Constant(5, 1.5));
  const Config arm_only = shippedConfig("uvms_kinematic.yaml", {"vehicle.lock=true", "controller.weights=[1, 2, 3, 4, 5]"});
  const Plant plant2(arm_only);
  EXPECT_EQ(controllerSettings(arm_only, plant2).solver.weights, (Eigen::VectorXd(5) << 1, 2, 3, 4, 5).finished());
  EXPECT_NO_THROW(makeRateController(c, plant));
}

// The value came from a --set, so the message names that override (a file's value: its line).
TEST(ControllerSetup, AWrongLengthNamesWhereItWasGivenTheKeyAndZeta) {
  const Config c = shippedConfig("wheeled_kinematic.yaml", {"controller.speed_limit=[1, 2, 3]"});
  const Plant plant(c);
  try {
    makeRateController(c, plant);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("--set controller.speed_limit=[1, 2, 3]: key 'controller.speed_limit': 3 values given", 0), 0u) << m;
    EXPECT_NE(m.find("zeta = [v, omega, arm_yaw, arm_shoulder, arm_elbow, arm_wrist]"), std::string::npos) << m;
  }
}

// The default ee task's gain is controller.gain: a gain the task refuses names that key.
TEST(ControllerSetup, AZeroGainNamesControllerGain) {
  const Config c = shippedConfig("planar_dls_inside.yaml", {"controller.gain=0"});
  const Plant plant(c);
  try {
    makeRateController(c, plant);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set controller.gain=0: key 'controller.gain': gains must be > 0", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace vmsim
