// The floating base (sim/vehicles/floating_base.h) on the shipped UVMS model (mjcf/uvms.xml).
#include "sim/vehicles/floating_base.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/config/config_error.h"
#include "core/kinematics/floating_base_kinematics.h"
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
  d->ctrl[fb->thrusters().actuators[0]] = 100.0;  // surge [N]
  d->ctrl[fb->thrusters().actuators[5]] = 50.0;   // yaw [N m]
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

// Checks every control tick of a dynamic run: each thrust within its ctrlrange; the body
// wrench B f equal to the loop's wrench on the commanded rows when the allocation was exact
// (s = 1), and s times it, the same direction, when it scaled (s < 1).
struct ThrustAudit : RunObserver {
  int ticks = 0, scaled = 0, exact = 0, exact_at_bound = 0;
  double worst_range = 0, worst_exact = 0, worst_direction = 0;
  void onTick(const Plant& p, const TickRecord& k) override {
    const auto* fb = static_cast<const FloatingBase*>(p.vehicle());
    const ThrusterLayout& t = fb->thrusters();
    for (int j = 0; j < t.size(); ++j) {
      const double c = k.data->ctrl[t.actuators[static_cast<size_t>(j)]];
      worst_range = std::max({worst_range, t.lo(j) - c, c - t.hi(j)});
    }
    const VehicleVelocityController& vc = *fb->controller();
    const Vector6d& got = vc.lastWrench();
    const Vector6d& want = vc.lastWanted();
    ++ticks;
    if (vc.lastScale() == 1.0) {
      ++exact;
      if (vc.lastAtBound()) ++exact_at_bound;
      worst_exact = std::max(worst_exact, (got - want).norm() / (1 + want.norm()));
    } else {
      ++scaled;
      worst_direction = std::max(worst_direction, (got - vc.lastScale() * want).norm() / (1 + want.norm()));
    }
  }
};

// The eight-thruster ROV holding station in a 1.26 m/s current (1.2, 0.4, 0) m/s: the drag,
// ~110 N, is about what its -40 .. 50 N thrusters can give upstream (no thrust lag here). No
// thrust ever leaves its range; wrenches within reach are reproduced to 1e-9, also while
// single thrusters sit at a bound (the others take over); the others keep their direction
// (1e-9). Per-thruster clipping (the former six-axis allocation) would change it.
TEST(FloatingBase, AllocationStaysInRangeAndKeepsTheWrenchDirection) {
  const Config c = shippedConfig("rov8_station_current.yaml", {"environment.current=[1.2, 0.4, 0]",
                                                               "vehicle.thruster_time_constant=0", "sim.duration=3"});
  ThrustAudit audit;
  RunOptions o;
  o.observers = {&audit};
  ASSERT_EQ(runExperiment(c, o).status, RunStatus::Ok);
  EXPECT_EQ(audit.worst_range, 0.0);
  EXPECT_GT(audit.scaled, 10);
  EXPECT_GT(audit.exact, 10);
  EXPECT_GT(audit.exact_at_bound, 0);  // 4 ticks: saturated thrusters, the wrench still exact
  EXPECT_LT(audit.worst_exact, 1e-9);
  EXPECT_LT(audit.worst_direction, 1e-9);
}

// The five-thruster AUV: B has no roll row, so nu and zeta hold the five actuated DOFs only
// (zeta = [u v w q r | arm]); the Jacobian's vehicle columns are those of the full floating
// base at the measured pose.
TEST(FloatingBase, UnderActuatedVehicleCommandsOnlyTheActuatedDofs) {
  Plant plant(shippedConfig("auv5_circle.yaml", {"vehicle.eta0=[0.1, 0.2, -0.3, 0.15, -0.1, 0.4]"}));
  EXPECT_EQ(plant.dofNames(), (std::vector<std::string>{"u", "v", "w", "q", "r", "arm_yaw", "arm_shoulder", "arm_elbow",
                                                        "arm_wrist_roll"}));
  EXPECT_FALSE(plant.vehicle()->turnsFreely());
  plant.refreshKinematics();
  Matrix6Xd J;
  plant.jacobian(&J);
  const Vehicle* v = plant.vehicle();
  const Matrix6d full =
      floatingBaseColumns(v->rotation(plant.data()), v->position(plant.data()), plant.endEffector().p);
  const int kept[5] = {0, 1, 2, 4, 5};
  for (int c = 0; c < 5; ++c) EXPECT_EQ((J.col(c) - full.col(kept[c])).norm(), 0.0) << c;
  Plant pitch_free(shippedConfig("auv5_circle.yaml", {"vehicle.dofs=[surge, sway, heave, yaw]"}));
  EXPECT_EQ(pitch_free.nnu(), 4);
}

// Naming a DOF the thrusters cannot produce, or an unknown one, is a config error with the
// key's line and the choices.
TEST(FloatingBase, VehicleDofsMustBeActuatedAndKnown) {
  try {
    Plant p(shippedConfig("auv5_circle.yaml", {"vehicle.dofs=[surge, roll]"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.dofs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot produce a pure roll"), std::string::npos) << e.what();
  }
  try {
    testing::inlineConfig(
        "model:\n  mjcf: ../mjcf/auv5_arm4.xml\nvehicle:\n  type: floating\n  body: auv\n"
        "  dofs: [surge, spin]\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.yaml:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'spin' is not a vehicle DOF; allowed: surge, sway, heave, roll, pitch, yaw"),
              std::string::npos)
        << e.what();
  }
}

// The thrust lags its command by a first order, f' = (u - f) / T: with the state frozen and
// ki = 0 the command u is constant, so after n steps of h the thrust is u (1 - exp(-n h / T)).
TEST(FloatingBase, ThrustLagsItsCommandByTheTimeConstant) {
  Plant plant(shippedConfig("uvms_dynamic.yaml", {"vehicle.thruster_time_constant=0.05", "vehicle.ki=0"}));
  auto* fb = const_cast<FloatingBase*>(static_cast<const FloatingBase*>(plant.vehicle()));
  mj_forward(plant.model(), plant.data());
  Eigen::VectorXd nu_cmd(6);
  nu_cmd << 0.2, 0, 0, 0, 0, 0.1;
  const double h = 0.002, T = 0.05;
  for (int n = 1; n <= 50; ++n) {
    fb->applyDynamic(plant.model(), plant.data(), nu_cmd, h);
    const Eigen::VectorXd& u = fb->controller()->lastCommand();
    const Eigen::VectorXd& f = fb->controller()->lastThrust();
    EXPECT_LE((f - u * (1 - std::exp(-n * h / T))).norm(), 1e-9 * u.norm()) << n;
  }
  EXPECT_GT(fb->controller()->lastCommand().norm(), 1.0);
}

// Station keeping in a current (configs/rov8_station_current.yaml, 0.2 m/s along x and
// 0.1 m/s along y, thrust lag 0.05 s): the drag is a constant disturbance in the world frame
// that the vehicle loop's integral takes out. Over the last 5 s the end effector stays on
// its static target within 2 mm, the ROV within 5 cm of where it started, and the thrust
// (world frame) points upstream, against the current.
TEST(FloatingBase, HoldsStationInACurrent) {
  const Config c = shippedConfig("rov8_station_current.yaml");
  struct Upstream : RunObserver {
    Eigen::Vector3d thrust = Eigen::Vector3d::Zero(), start = Eigen::Vector3d::Zero();
    double late_err = 0, late_drift = 0;
    void onTick(const Plant& p, const TickRecord& k) override {
      const auto* fb = static_cast<const FloatingBase*>(p.vehicle());
      if (k.index == 0) start = fb->position(k.data);
      if (k.t < 10) return;
      thrust += fb->rotation(k.data) * fb->controller()->lastWrench().head<3>();
      late_err = std::max(late_err, k.pos_err);
      late_drift = std::max(late_drift, (fb->position(k.data) - start).norm());
    }
  } up;
  RunOptions o;
  o.observers = {&up};
  ASSERT_EQ(runExperiment(c, o).status, RunStatus::Ok);
  const Eigen::Vector3d current(0.2, 0.1, 0);
  EXPECT_LT(up.late_err, 2e-3);
  EXPECT_LT(up.late_drift, 0.05);
  EXPECT_LT(up.thrust.dot(current) / (up.thrust.norm() * current.norm()), -0.95);
  const Plant plant(c);
  EXPECT_EQ(plant.current(), current);  // into mjOption.wind, the fluid model's medium velocity
}

}  // namespace
}  // namespace vmsim
