// Building the controller from a config (sim/controller_setup.h): per-DOF lists over zeta, with
// and without the vehicle locked, and the error that names the DOFs.
#include "sim/controller_setup.h"

#include <gtest/gtest.h>

#include "tests/sim/vehicle_test_support.h"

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
  EXPECT_EQ(s.speed_limit[0], 0.6);  // u [m/s]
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
  const Config arm_only =
      shippedConfig("uvms_kinematic.yaml", {"vehicle.lock=true", "controller.weights=[1, 2, 3, 4, 5]"});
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
    EXPECT_EQ(m.rfind("--set controller.speed_limit=[1, 2, 3]: key 'controller.speed_limit': 3 values given", 0), 0u)
        << m;
    EXPECT_NE(m.find("zeta = [v, omega, arm_yaw, arm_shoulder, arm_elbow, arm_wrist]"), std::string::npos) << m;
  }
}

// controller.gain: 0 (the schema allows it) is the feedforward-only law zeta = J# sigma_d_dot,
// as before the task stack: computed independently with the solver on J and the target velocity.
TEST(ControllerSetup, AZeroGainIsTheFeedforwardOnlyLaw) {
  const Config c = shippedConfig("planar_dls_inside.yaml", {"controller.gain=0"});
  Plant plant(c);
  RateController controller = makeRateController(c, plant);
  const Target target(c.target);
  const TargetState ts = target.at(0.7);
  plant.beginTick(ts);
  Matrix6Xd J(6, plant.nzeta());
  plant.jacobian(&J);
  Eigen::VectorXd q;
  const RateCommand& cmd = controller.tick(controllerInputs(plant, J, ts, &q), 0.01);
  Eigen::MatrixXd Jt;
  taskJacobian(c.task, J, &Jt);
  Eigen::VectorXd sd;
  taskVelocity(c.task, ts.v, ts.w, &sd);
  SolveResult direct;
  makeSolver(c.controller.method, c.controller.solver)->solve(Jt, sd, &direct);
  EXPECT_GT(cmd.error.norm(), 1e-6);  // there is an error to feed back, and it is not
  EXPECT_LT((cmd.zeta - direct.zeta).norm(), 1e-12) << cmd.zeta.transpose() << " vs " << direct.zeta.transpose();
}

}  // namespace
}  // namespace vmsim
