// The distances of the vehicle_altitude and obstacle tasks against closed forms and their
// Jacobians against finite differences of the distances over zeta, on the shipped UVMS over
// its seabed and on models written here the way users write theirs (default classes, a rock on
// the seabed, an arm of capsules with a sphere in its way).
#include "sim/distance_sensors.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/sim/model/model_test_support.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::shippedConfig;

// d(zeta): the readings after moving the plant by zeta over dt (kinematic mode's exact step),
// restored afterwards.
Eigen::VectorXd readingsAfter(Plant* plant, DistanceSensors* s, const Eigen::VectorXd& zeta, double dt) {
  const std::vector<double> qpos(plant->data()->qpos, plant->data()->qpos + plant->model()->nq);
  plant->integrateKinematic(zeta, dt);
  s->measure(plant, plant->data());
  const Eigen::VectorXd d = s->readings()[0].d;
  std::copy(qpos.begin(), qpos.end(), plant->data()->qpos);
  plant->refreshKinematics();
  return d;
}

// Each column of the reading's Jacobian against the central difference over that DOF of zeta.
void expectJacobianIsTheFiniteDifference(Plant* plant, DistanceSensors* s, double tol) {
  s->measure(plant, plant->data());
  const Eigen::MatrixXd J = s->readings()[0].J;
  const double h = 1e-6;
  for (int k = 0; k < plant->nzeta(); ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(plant->nzeta(), k);
    const Eigen::VectorXd fd = (readingsAfter(plant, s, e, h) - readingsAfter(plant, s, -e, h)) / (2 * h);
    for (Eigen::Index r = 0; r < fd.size(); ++r) {
      if (!std::isfinite(s->readings()[0].d[r])) continue;
      EXPECT_NEAR(J(r, k), fd[r], tol) << "row " << r << ", DOF " << plant->dofNames()[static_cast<size_t>(k)];
    }
  }
}

TEST(DistanceSensors, AltitudeIsTheHeightOverTheSeabedPastTheRobotsOwnGeoms) {
  const Config c = shippedConfig("uvms_kinematic.yaml", {"tasks=[{type: vehicle_altitude, min: 1}, {type: ee}]",
                                                         "vehicle.eta0=[0.3, -0.2, 0.4, 0.1, -0.05, 0.7]"});
  Plant plant(c);
  DistanceSensors s(c, plant);
  ASSERT_EQ(s.rows(s.sensorOf(0)), 1);
  s.measure(&plant, plant.data());
  // the seabed plane is at z = -2.5; the hull and the arm below the origin are the robot's own
  EXPECT_NEAR(s.readings()[0].d[0], 0.4 + 2.5, 1e-9);
  expectJacobianIsTheFiniteDifference(&plant, &s, 1e-6);
}

const char* kRovOverRock = R"(<mujoco model="rov_over_rock">
  <default>
    <geom density="1000"/>
    <default class="link"><geom type="capsule" size="0.03"/></default>
  </default>
  <worldbody>
    <geom name="seabed" type="plane" size="5 5 .1"/>
    <geom name="rock" type="box" pos="0.1 0 0.15" size="0.4 0.4 0.15"/>
    <body name="rov" pos="0 0 1.2">
      <freejoint/>
      <geom name="hull" type="box" size=".3 .2 .1"/>
      <body name="upper" pos=".25 0 -.1" childclass="link">
        <joint name="shoulder" axis="0 1 0"/>
        <geom fromto="0 0 0 0 0 -.3"/>
        <body name="fore" pos="0 0 -.3" childclass="link">
          <joint name="elbow" axis="0 1 0"/>
          <geom fromto="0 0 0 .25 0 0"/>
          <site name="ee" pos=".25 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

TEST(DistanceSensors, AltitudeOverARockOnTheSeabedOfAUserModel) {
  const std::string path = testing::writeModelFile("rov.xml", kRovOverRock);
  const Config c = inlineConfig("model:\n  mjcf: " + path +
                                "\n  q0: [0.2, 0.4]\nvehicle:\n  type: floating\n  body: rov\n"
                                "tasks:\n  - {type: vehicle_altitude, min: 0.5}\n  - {type: ee}\n");
  Plant plant(c);
  DistanceSensors s(c, plant);
  s.measure(&plant, plant.data());
  EXPECT_NEAR(s.readings()[0].d[0], 1.2 - 0.3, 1e-9);  // the rock's top at z = 0.3
  expectJacobianIsTheFiniteDifference(&plant, &s, 1e-6);
}

const char* kArmAndBall = R"(<mujoco model="arm_and_ball">
  <default><joint axis="0 0 1"/><geom type="capsule" size="0.04"/></default>
  <worldbody>
    <geom name="ball" type="sphere" pos="0.45 0.3 0" size="0.08"/>
    <geom name="post" type="box" pos="-0.4 0.2 0" size="0.05 0.05 0.3"/>
    <body name="l1">
      <joint name="j1"/>
      <geom name="link1" fromto="0 0 0 0.4 0 0"/>
      <body name="l2" pos="0.4 0 0">
        <joint name="j2"/>
        <geom name="link2" fromto="0 0 0 0.3 0 0"/>
        <site name="ee" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

// link2 (a capsule: its segment and radius 0.04) against the ball (centre c, radius 0.08):
// the distance is |c - closest point of the segment| - 0.04 - 0.08.
TEST(DistanceSensors, ClearanceOfACapsuleToASphereIsTheClosedFormAndItsJacobianTheFiniteDifference) {
  const std::string path = testing::writeModelFile("arm.xml", kArmAndBall);
  const Config c = inlineConfig("model:\n  mjcf: " + path +
                                "\n  q0: [0.3, 0.5]\ntask:\n  space: planar\n"
                                "tasks:\n  - {type: obstacle, geoms: [ball, post], min_distance: 0.02, margin: 0.5}\n"
                                "  - {type: ee}\n");
  Plant plant(c);
  DistanceSensors s(c, plant);
  ASSERT_EQ(s.rows(0), 2);  // bodies l1 and l2
  s.measure(&plant, plant.data());
  const double q1 = 0.3, q2 = 0.5;
  const Eigen::Vector2d a(0.4 * std::cos(q1), 0.4 * std::sin(q1));
  const Eigen::Vector2d b = a + 0.3 * Eigen::Vector2d(std::cos(q1 + q2), std::sin(q1 + q2));
  const Eigen::Vector2d ball(0.45, 0.3);
  const double u = std::clamp((ball - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  const double expected = (ball - (a + u * (b - a))).norm() - 0.04 - 0.08;
  EXPECT_NEAR(s.readings()[0].d[1], expected, 1e-9);
  expectJacobianIsTheFiniteDifference(&plant, &s, 1e-6);
  const Config typo = inlineConfig("model:\n  mjcf: " + path +
                                   "\ntask:\n  space: planar\n"
                                   "tasks:\n  - {type: obstacle, geoms: [bal], min_distance: 0.02}\n  - {type: ee}\n");
  try {
    Plant p2(typo);
    DistanceSensors bad(typo, p2);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("geom 'bal' not found (did you mean 'ball'?)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vmsim
