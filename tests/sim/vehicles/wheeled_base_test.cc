// The wheeled base (sim/vehicles/wheeled_base.h) on the shipped model (mjcf/wheeled_arm.xml).
#include "sim/vehicles/wheeled_base.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/sim/vehicle_test_support.h"

namespace vmsim {
namespace {

using testing::Recorder;
using testing::runRecorded;
using testing::shippedConfig;

const std::vector<std::string> kGenericState = {"vehicle.eta0=[0.7, -0.4, 0.1, 0, 0, 2.3]",
                                                "model.q0=[0.4, 0.6, 1.0, 0.3]"};

// zeta = [v omega | arm]; the wheel hinges are the vehicle's, not the arm's.
TEST(WheeledBase, ZetaIsVOmegaThenTheArmWithoutTheWheels) {
  Plant plant(shippedConfig("wheeled_kinematic.yaml"));
  const std::vector<std::string> expected = {"v", "omega", "arm_yaw", "arm_shoulder", "arm_elbow", "arm_wrist"};
  EXPECT_EQ(plant.dofNames(), expected);
  const auto* wb = static_cast<const WheeledBase*>(plant.vehicle());
  EXPECT_DOUBLE_EQ(wb->wheelRadius(), 0.1);    // from the wheel cylinder
  EXPECT_NEAR(wb->trackWidth(), 0.48, 1e-12);  // wheel anchors at y = +-0.24
}

// Each column of J equals the central finite difference of the end-effector pose under the
// plant's exact unicycle integration (v, omega) or the joint's (arm). h = 1e-6, O(h^2):
// tolerance 1e-7.
TEST(WheeledBase, JacobianColumnsEqualFiniteDifferencesOfTheUnicycleModel) {
  Plant plant(shippedConfig("wheeled_kinematic.yaml", kGenericState));
  testing::expectJacobianEqualsFiniteDifferences(&plant, 1e-6, 1e-7);
  Matrix6Xd J;
  plant.jacobian(&J);
  // the v column is the heading, the omega column turns about the axle midpoint
  EXPECT_NEAR(J(0, 0), std::cos(2.3), 1e-12);
  EXPECT_NEAR(J(1, 0), std::sin(2.3), 1e-12);
  EXPECT_DOUBLE_EQ(J(5, 1), 1.0);
}

// Independent check through MuJoCo's own Jacobian w.r.t. qvel. The unicycle motion (v, omega)
// of the axle midpoint A is the free joint velocity qvel = M [v; omega] with
//   linear (world, at the chassis origin O):  v h + omega z x (p_O - p_A),
//   angular (body frame):                     omega R^T z,
// so J_nu = [Jp_free; Jr_free] M from mj_jacSite. Different algebra, same kinematics: 1e-12.
TEST(WheeledBase, VehicleColumnsAgreeWithMujocoJacobianThroughTheFreeJointConvention) {
  Plant plant(shippedConfig("wheeled_kinematic.yaml", kGenericState));
  plant.refreshKinematics();
  Matrix6Xd J;
  plant.jacobian(&J);
  const Vehicle* veh = plant.vehicle();
  const Eigen::MatrixXd J_qvel = testing::mujocoSiteJacobian(plant);
  const int a = veh->freeDofAdr();
  const Eigen::Matrix3d R = veh->rotation(plant.data());
  const double psi = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Vector3d h(std::cos(psi), std::sin(psi), 0), z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d lever = veh->position(plant.data()) - veh->referencePoint(plant.data());
  Eigen::Matrix<double, 6, 2> M = Eigen::Matrix<double, 6, 2>::Zero();
  M.block<3, 1>(0, 0) = h;
  M.block<3, 1>(0, 1) = z.cross(lever);
  M.block<3, 1>(3, 1) = R.transpose() * z;
  EXPECT_NEAR((J.leftCols<2>() - J_qvel.middleCols<6>(a) * M).norm(), 0.0, 1e-12);
}

// Kinematic mode never slips: over the whole shipped run, each control period moves the
// axle midpoint A along the chord of a circular arc, i.e. along the mean heading
// psi + omega dt / 2, with zero lateral component (to rounding, 1e-12 m per tick), the
// chassis keeps its height, roll and pitch, and the measured lateral speed is 0.
TEST(WheeledBase, KinematicModeNeverSlipsSideways) {
  Recorder rec;
  const RunResult r = runRecorded(shippedConfig("wheeled_kinematic.yaml"), &rec);
  ASSERT_EQ(r.status, RunStatus::Ok);
  ASSERT_GT(r.vehicle.distance, 3.0);  // it really drove
  double worst = 0;
  for (size_t k = 1; k < rec.ticks.size(); ++k) {
    const auto& a = rec.ticks[k - 1];
    const auto& b = rec.ticks[k];
    const double psi_mid = 0.5 * (a.eta[5] + b.eta[5] + (std::abs(b.eta[5] - a.eta[5]) > M_PI ? 2 * M_PI : 0.0));
    const Eigen::Vector3d dA = b.ref - a.ref;
    worst = std::max(worst, std::abs(-std::sin(psi_mid) * dA.x() + std::cos(psi_mid) * dA.y()));
    EXPECT_NEAR(b.eta[2], 0.1, 1e-12);
    EXPECT_NEAR(b.eta[3], 0.0, 1e-12);
    EXPECT_NEAR(b.eta[4], 0.0, 1e-12);
    EXPECT_NEAR(b.slip, 0.0, 1e-12);
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(r.vehicle.field("peak_lateral_slip_mps"), 1e-12);
}

// Dynamic mode: the base drives only through wheel-floor friction. Stated bound: the peak
// lateral slip speed of the axle midpoint (sampled every physics step) stays below
// 0.02 m/s over the shipped figure-8 (measured ~0.005 m/s, at forward speeds up to
// ~0.7 m/s); it is not zero (real contacts), and the base covers the path (> 5 m).
TEST(WheeledBase, DynamicModeSlipsOnlySlightly) {
  Recorder rec;
  const RunResult r = runRecorded(shippedConfig("wheeled_dynamic.yaml"), &rec);
  ASSERT_EQ(r.status, RunStatus::Ok);
  EXPECT_LT(r.vehicle.field("peak_lateral_slip_mps"), 0.02);
  EXPECT_GT(r.vehicle.field("peak_lateral_slip_mps"), 1e-5);
  EXPECT_GT(r.vehicle.distance, 5.0);
  // the measured (v, omega) follows the command: mean |error| < 10% of the mean |command|
  double err = 0, mag = 0;
  for (const auto& s : rec.ticks) {
    err += (s.nu - s.zeta.head<2>()).cwiseAbs().sum();
    mag += s.zeta.head<2>().cwiseAbs().sum();
  }
  EXPECT_LT(err, 0.1 * mag);
}

// Wheel speeds in dynamic mode: the chassis moves by rolling, its forward speed is
// r (omega_L + omega_R) / 2 of the measured wheel speeds to within 3% once rolling (a
// straight drive at 0.4 m/s; the arm is made so expensive that the base does the work).
TEST(WheeledBase, DrivesThroughTheWheels) {
  struct WheelObserver : RunObserver {
    void onTick(const Plant& p, const TickRecord& r) override {
      if (r.t < 1.0) return;  // after the start-up transient
      const auto* wb = static_cast<const WheeledBase*>(p.vehicle());
      const WheelSpeeds w = wb->wheelSpeeds(p.data());
      const double rolled = wb->wheelRadius() * (w.left + w.right) / 2;
      const Eigen::Vector3d vA = wb->axleVelocity(p.data());
      worst = std::max(worst, std::abs(vA.norm() - rolled) / std::max(rolled, 1e-3));
      min_speed = std::min(min_speed, vA.norm());
    }
    double worst = 0, min_speed = 1e9;
  } obs;
  Config c = shippedConfig("wheeled_dynamic.yaml",
                           {"sim.duration=3", "target.path=line", "target.velocity=[0.4, 0, 0]",
                            "target.point=[0.6548, 0, 0.4786]", "controller.weights=[1, 1, 1e4, 1e4, 1e4, 1e4]"});
  RunOptions o;
  o.observers.push_back(&obs);
  const RunResult r = runExperiment(c, o);
  ASSERT_EQ(r.status, RunStatus::Ok);
  EXPECT_GT(obs.min_speed, 0.3);  // it is driving
  EXPECT_LT(obs.worst, 0.03);
  EXPECT_NEAR(r.vehicle.final_pose[0], 1.2, 0.05);  // 0.4 m/s for 3 s
}

}  // namespace
}  // namespace vmsim
