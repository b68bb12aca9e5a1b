// The thrusters read from a model (sim/vehicles/thrusters.h): B against what MuJoCo applies.
#include "sim/vehicles/thrusters.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/config/config_error.h"
#include "sim/model/model_file.h"
#include "sim/model/model_report.h"
#include "tests/repo_path.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

// A hull with three thrusters at poses of every kind: a <motor> on a rotated, displaced site,
// a <general> with gain 2 and a gear with a torque part, and a pure-torque gear; plus an
// actuator that is not on the vehicle.
const char* kThrusterHull = R"(<mujoco model="thruster_hull">
  <worldbody>
    <body name="hull" pos="0.3 -0.2 1.0">
      <freejoint/>
      <geom type="box" size="0.3 0.2 0.1" density="1000"/>
      <site name="a" pos="0.25 -0.15 0.05" euler="0.3 -0.4 0.9"/>
      <site name="b" pos="-0.2 0.1 -0.08" quat="0.9 0.1 -0.3 0.2"/>
      <site name="c" pos="0.1 0.1 0.1"/>
      <body name="arm" pos="0.3 0 0">
        <joint name="j" type="hinge" axis="0 0 1"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0.2 0 0" density="1000"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="t_motor" site="a" gear="1 0 0 0 0 0" ctrllimited="true" ctrlrange="-40 50"/>
    <general name="t_general" site="b" gear="0.2 0.5 -0.8 0.05 0 -0.1" gainprm="2"/>
    <motor name="t_torque" site="c" gear="0 0 0 0 0 1"/>
    <motor name="arm_motor" joint="j"/>
  </actuator>
</mujoco>)";

struct Loaded {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Loaded() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

void load(const std::string& xml, Loaded* l) {
  char err[512] = "";
  l->m = mj_loadXML(testing::writeModelFile("hull.xml", xml).c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(l->m, nullptr) << err;
  l->d = mj_makeData(l->m);
}

// One unit of ctrl on thruster j gives MuJoCo's generalized force on the free joint,
// qfrc = [world force; body torque about the body origin]; as a body wrench that is
// [R^T qfrc_lin; qfrc_ang], which must be column j of B (at a rotated vehicle, so that the
// frames matter). The arm's joint (not a thruster) is left out.
TEST(Thrusters, AllocationMatrixIsTheWrenchMujocoApplies) {
  Loaded l;
  load(kThrusterHull, &l);
  const int body = mj_name2id(l.m, mjOBJ_BODY, "hull");
  const ThrusterLayout t = readThrusters(l.m, body);
  ASSERT_EQ(t.size(), 3);
  EXPECT_EQ(t.names, (std::vector<std::string>{"t_motor", "t_general", "t_torque"}));
  EXPECT_EQ(t.lo(0), -40);
  EXPECT_EQ(t.hi(0), 50);
  EXPECT_TRUE(std::isinf(t.hi(1)));
  EXPECT_EQ(t.gain(1), 2);
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.8, 0.3, -0.4, 0.33).normalized();
  for (int k = 0; k < 4; ++k) l.d->qpos[3 + k] = q.coeffs()[(k + 3) % 4];  // w x y z
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const int adr = l.m->jnt_dofadr[l.m->body_jntadr[body]];
  for (int j = 0; j < t.size(); ++j) {
    for (int a = 0; a < l.m->nu; ++a) l.d->ctrl[a] = 0;
    l.d->ctrl[t.actuators[static_cast<size_t>(j)]] = 1.0;
    mj_forward(l.m, l.d);
    const mjtNum* f = l.d->qfrc_actuator + adr;
    Eigen::Matrix<double, 6, 1> w;
    w << R.transpose() * Eigen::Vector3d(f[0], f[1], f[2]), Eigen::Vector3d(f[3], f[4], f[5]);
    EXPECT_NEAR((t.B.col(j) - w).norm(), 0.0, 1e-12) << t.names[static_cast<size_t>(j)];
  }
  // 3 thrusters span 3 directions; of the unit wrenches only pure yaw (t_torque) is among them
  EXPECT_EQ(t.actuatedText(), "yaw");
}

// The six unit-axis thrusters of the shipped UVMS: B = I, all six DOFs actuated.
TEST(Thrusters, SixUnitAxesAtTheOriginGiveTheIdentity) {
  char err[512] = "";
  mjModel* m = mj_loadXML(testing::repoPath("mjcf/uvms.xml").c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(m, nullptr) << err;
  const ThrusterLayout t = readThrusters(m, mj_name2id(m, mjOBJ_BODY, "vehicle"));
  EXPECT_EQ(t.B, Eigen::MatrixXd::Identity(6, 6));
  EXPECT_EQ(t.actuatedText(), "surge, sway, heave, roll, pitch, yaw");
  mj_deleteModel(m);
}

// A site actuator that is not a force per ctrl (a position servo) is refused, named.
TEST(Thrusters, ASiteServoIsNotAThruster) {
  std::string xml = kThrusterHull;
  xml.replace(xml.find("<motor name=\"t_torque\""), std::string("<motor name=\"t_torque\"").size(),
              "<position kp=\"10\" name=\"t_torque\"");
  Loaded l;
  load(xml, &l);
  try {
    readThrusters(l.m, mj_name2id(l.m, mjOBJ_BODY, "hull"));
    FAIL() << "no error";
  } catch (const KeyError& e) {
    EXPECT_EQ(e.key(), "vehicle.body");
    EXPECT_NE(std::string(e.what()).find("'t_torque'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a fixed gain times ctrl"), std::string::npos) << e.what();
  }
}

// `vmsim inspect MODEL` prints B of the vehicle body with the DOFs it actuates: for the
// eight-thruster ROV, a 45 deg horizontal thruster gives cos 45 of its thrust in surge and in
// sway, and the layout actuates all six DOFs; the five-thruster AUV has no roll authority.
TEST(Thrusters, InspectPrintsTheAllocationMatrixAndItsDofs) {
  const nlohmann::ordered_json rov =
      modelReport(loadModelFile(testing::repoPath("mjcf/rov8_arm4.xml")), "rov8_arm4.xml");
  ASSERT_EQ(rov["vehicle_thrusters"].size(), 1u);
  const nlohmann::ordered_json& v = rov["vehicle_thrusters"][0];
  EXPECT_EQ(v["body"], "rov");
  EXPECT_EQ(v["thrusters"].size(), 8u);
  EXPECT_EQ(v["actuated_dofs"], "surge, sway, heave, roll, pitch, yaw");
  EXPECT_NEAR(v["allocation_matrix"][0][0].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(v["allocation_matrix"][1][0].get<double>(), std::sqrt(0.5), 1e-12);
  const std::string text = modelReportText(rov);
  EXPECT_NE(text.find("allocation matrix B"), std::string::npos) << text;
  EXPECT_NE(text.find("actuated DOFs: surge, sway, heave, roll, pitch, yaw"), std::string::npos) << text;
  const nlohmann::ordered_json auv =
      modelReport(loadModelFile(testing::repoPath("mjcf/auv5_arm4.xml")), "auv5_arm4.xml");
  EXPECT_EQ(auv["vehicle_thrusters"][0]["actuated_dofs"], "surge, sway, heave, pitch, yaw");
}

}  // namespace
}  // namespace vmsim
