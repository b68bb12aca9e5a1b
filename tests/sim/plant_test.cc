// The MuJoCo plant against the DH model: mj_jacSite on the shipped MJCF (and on MJCF that
// vmsim generates from DH tables) equals the seeds' DH Jacobian, and the site pose equals
// DH forward kinematics, at random configurations.
#include "sim/plant.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/control/target.h"
#include "core/kinematics/geometric_jacobian.h"
#include "sim/model/model_report.h"
#include "tests/sim/model/model_test_support.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::repoPath;
using testing::shippedConfig;

std::vector<DhRow> dhTableFile(const std::string& rel) {
  return parseDhRows(YAML::LoadFile(repoPath(rel))["joints"], rel);
}

// Compares plant and DH chain at `trials` random configurations.
void expectPlantMatchesDh(Plant* plant, const DhChain& chain, int trials, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> qd(-2.5, 2.5);
  ASSERT_EQ(plant->nzeta(), chain.dof());
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i)
      q[i] = chain.rows()[static_cast<size_t>(i)].type == JointType::Prismatic ? 0.2 * qd(rng) : qd(rng);
    plant->setArmPositions(q);
    Matrix6Xd J_mj;
    plant->jacobian(&J_mj);
    const Matrix6Xd J_dh = geometricJacobian(chain, q);
    EXPECT_LT((J_mj - J_dh).cwiseAbs().maxCoeff(), 1e-9) << "q = " << q.transpose() << "\nMuJoCo\n"
                                                         << J_mj << "\nDH\n"
                                                         << J_dh;
    const Eigen::Isometry3d T = chain.forward(q);
    const Frame ee = plant->endEffector();
    EXPECT_LT((ee.p - T.translation()).norm(), 1e-9);
    EXPECT_LT((ee.R - T.linear()).norm(), 1e-9);
  }
}

TEST(Plant, ShippedArm6MjcfHasTheKinematicsOfItsDhTable) {
  Plant plant(inlineConfig("model:\n  mjcf: ../mjcf/arm6.xml\n"));
  expectPlantMatchesDh(&plant, DhChain(dhTableFile("mjcf/arm6_dh.yaml")), 25, 1);
}

// mjcf/arm7.xml is generated from mjcf/arm7_dh.yaml (`vmsim mjcf`): same kinematics, and its
// joints are limited with the table's ranges.
TEST(Plant, ShippedArm7MjcfHasTheKinematicsAndRangesOfItsDhTable) {
  Plant plant(inlineConfig("model:\n  mjcf: ../mjcf/arm7.xml\n"));
  const std::vector<DhRow> rows = dhTableFile("mjcf/arm7_dh.yaml");
  expectPlantMatchesDh(&plant, DhChain(rows), 25, 3);
  const JointRanges r = plant.armRanges();
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(r.lo[static_cast<Eigen::Index>(i)], rows[i].lo, 1e-12);
    EXPECT_NEAR(r.hi[static_cast<Eigen::Index>(i)], rows[i].hi, 1e-12);
  }
}

TEST(Plant, ShippedPlanarMjcfHasTheKinematicsOfItsDhTable) {
  Plant plant(inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n"));
  expectPlantMatchesDh(&plant, DhChain(dhTableFile("mjcf/planar2_dh.yaml")), 10, 2);
}

TEST(Plant, GeneratedMjcfFromRandomDhTablesMatchesTheDhJacobian) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> len(-0.4, 0.4), ang(-M_PI, M_PI);
  for (int table = 0; table < 6; ++table) {
    std::string yaml = "model:\n  dh:\n";
    std::vector<DhRow> rows;
    for (int i = 0; i < 5; ++i) {
      DhRow r;
      r.type = (i + table) % 3 == 1 ? JointType::Prismatic : JointType::Revolute;
      r.d = len(rng);
      r.a = len(rng);
      r.alpha = ang(rng);
      r.theta = ang(rng);
      rows.push_back(r);
      char line[256];
      std::snprintf(line, sizeof(line), "    - {type: %s, d: %.17g, a: %.17g, alpha: %.17g, theta: %.17g}\n",
                    r.type == JointType::Prismatic ? "prismatic" : "revolute", r.d, r.a, r.alpha, r.theta);
      yaml += line;
    }
    Plant plant(inlineConfig(yaml));
    expectPlantMatchesDh(&plant, DhChain(rows), 5, 100 + static_cast<unsigned>(table));
  }
}

TEST(Plant, UnknownSiteOrJointListsTheValidNames) {
  try {
    Plant p(inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n  site: tool\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("site 'tool' not found"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("sites are: ee"), std::string::npos) << e.what();
  }
  try {
    Plant p(inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n  joints: [theta1, theta3]\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("joints are: theta1, theta2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Plant(inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n  q0: [1, 2, 3]\n")), ConfigError);
}

TEST(Plant, KinematicIntegrationOfHingesIsExact) {
  Plant plant(inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n  q0: [0.1, 0.2]\n"));
  plant.integrateKinematic(Eigen::Vector2d(0.5, -1.0), 0.2);
  EXPECT_TRUE(plant.armPositions().isApprox(Eigen::Vector2d(0.2, 0.0), 1e-15));
  EXPECT_NEAR(plant.data()->time, 0.2, 1e-15);
}

TEST(Plant, StepInKinematicModeIsTheExactIntegration) {
  Plant plant(inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n  q0: [0.1, 0.2]\n"));
  const StepReport r = plant.step(Eigen::Vector2d(0.5, -1.0), 0.2);
  EXPECT_EQ(r.physics_steps, 0);
  EXPECT_FALSE(r.unstable);
  EXPECT_TRUE(plant.armPositions().isApprox(Eigen::Vector2d(0.2, 0.0), 1e-15));
  EXPECT_NEAR(plant.data()->time, 0.2, 1e-15);
}

// Dynamic mode: one control period is dt / timestep physics steps (MuJoCo's clock says so),
// and the joint velocity loop drives the arm towards the commanded velocity: from rest, the
// first-order loop of bandwidth kv reaches about 1 - exp(-kv t) of it.
TEST(Plant, StepInDynamicModeRunsThePhysicsStepsOfOnePeriod) {
  Plant plant(
      inlineConfig("model:\n  mjcf: ../mjcf/planar2.xml\n  q0: [0.3, 0.6]\n"
                   "sim:\n  mode: dynamic\n  timestep: 0.001\n"
                   "low_level:\n  kv: 80\n  ki: 0\n"));
  const Eigen::Vector2d qdot_cmd(0.2, -0.1);
  long steps = 0;
  for (int k = 0; k < 20; ++k) {
    const StepReport r = plant.step(qdot_cmd, 0.005);
    ASSERT_FALSE(r.unstable);
    EXPECT_EQ(r.physics_steps, 5);
    steps += r.physics_steps;
  }
  EXPECT_NEAR(plant.data()->time, 0.1, 1e-12);
  EXPECT_EQ(steps, 100);
  const Eigen::Vector2d qdot(plant.data()->qvel[plant.armDofAddresses()[0]],
                             plant.data()->qvel[plant.armDofAddresses()[1]]);
  // 1 - exp(-80 * 0.1) = 0.99966: within 1 % of the command (the discrete loop's lag and the
  // arm's coupling account for the rest).
  EXPECT_LT((qdot - qdot_cmd).norm(), 0.01 * qdot_cmd.norm()) << qdot.transpose();
}

// Dynamic mode: beginTick runs the period's first mj_step1 and step() does not repeat it.
// Against a plant whose tick only refreshes the kinematics (mj_kinematics + mj_comPos, then
// step() runs its own mj_step1): the positions the controller reads are the same bit for bit,
// the velocity stage (cvel) is now that of the current state as mj_forward computes it (before:
// of one physics step earlier), and the physics is the same, bit for bit on a fixed base; on a
// free joint up to rounding, because MuJoCo 2.2.2's mj_kinematics normalises the qpos
// quaternion in place and the refreshing plant normalises it twice per tick (last bits).
void expectSameStepsAsRefreshingPlant(const std::string& config, double qpos_tolerance) {
  const Config c = shippedConfig(config);
  Plant a(c), b(c);
  const Target target(c.target);
  const double dt = c.sim.timestep * c.sim.control_every;
  const mjModel* m = a.model();
  mjData* scratch = mj_makeData(m);
  Eigen::VectorXd zeta(a.nzeta());
  for (int k = 0; k < 40; ++k) {
    const TargetState ts = target.at(k * dt);
    a.beginTick(ts);
    b.showTarget(ts);
    b.refreshKinematics();
    for (int i = 0; i < 3 * m->nsite; ++i) {
      if (qpos_tolerance == 0)
        ASSERT_EQ(a.data()->site_xpos[i], b.data()->site_xpos[i]) << config << " tick " << k;
      else
        ASSERT_NEAR(a.data()->site_xpos[i], b.data()->site_xpos[i], qpos_tolerance) << config << " tick " << k;
    }
    mj_copyData(scratch, m, a.data());
    mj_forward(m, scratch);
    for (int i = 0; i < 6 * m->nbody; ++i)
      ASSERT_NEAR(a.data()->cvel[i], scratch->cvel[i], 1e-12) << config << " tick " << k;
    for (Eigen::Index i = 0; i < zeta.size(); ++i) zeta[i] = 0.05 * std::sin(0.3 * k + static_cast<double>(i));
    ASSERT_EQ(a.step(zeta, dt).physics_steps, c.sim.control_every);
    ASSERT_EQ(b.step(zeta, dt).physics_steps, c.sim.control_every);
    for (int i = 0; i < m->nq; ++i) {
      if (qpos_tolerance == 0)
        ASSERT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << config << " tick " << k;
      else
        ASSERT_NEAR(a.data()->qpos[i], b.data()->qpos[i], qpos_tolerance) << config << " tick " << k;
    }
  }
  mj_deleteData(scratch);
}

TEST(Plant, BeginTickRunsThePeriodsFirstStep1AndLeavesThePhysicsAlone) {
  expectSameStepsAsRefreshingPlant("arm6_dynamic.yaml", 0);
  expectSameStepsAsRefreshingPlant("uvms_dynamic.yaml", 1e-13);
}

TEST(Plant, TargetMocapBodyFollowsTheTarget) {
  Plant plant(inlineConfig("model:\n  mjcf: ../mjcf/arm6.xml\n"));
  ASSERT_GE(plant.targetMocapId(), 0);
  TargetState s;
  s.p = Eigen::Vector3d(0.1, 0.2, 0.3);
  plant.showTarget(s);
  plant.refreshKinematics();
  const int body = mj_name2id(plant.model(), mjOBJ_BODY, "target");
  EXPECT_NEAR(plant.data()->xpos[3 * body + 2], 0.3, 1e-15);
}

TEST(Plant, BadMjcfIsAClearError) {
  // MuJoCo 2.2.2: a range without limited="true" is an error (autolimits defaults to false).
  const auto message = [](const std::string& xml, const std::string& name) -> std::string {
    try {
      loadMjcfString(xml, name);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(loaded)";
  };
  const std::string e1 =
      message("<mujoco><worldbody><body><joint type='hinge' range='0 1'/></body></worldbody></mujoco>", "x.xml");
  EXPECT_NE(e1.find("x.xml: cannot load MJCF"), std::string::npos) << e1;
  EXPECT_NE(e1.find("limited"), std::string::npos) << e1;
  const std::string e2 = message("<mujoco><bogus/></mujoco>", "bogus.xml");
  EXPECT_NE(e2.find("bogus.xml: cannot load MJCF"), std::string::npos) << e2;
  EXPECT_THROW(loadMjcfFile("/nonexistent/model.xml"), std::runtime_error);
}

// Models users bring: the Menagerie-style inline arm (tests/sim/model/model_test_support.h).
std::string menagerieArm() { return testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm); }

TEST(Plant, DefaultJointsAreTheChainToTheEndEffectorNotTheFingers) {
  Plant plant(inlineConfig("model:\n  mjcf: " + menagerieArm() + "\n  site: grasp\n"));
  EXPECT_EQ(plant.armJointNames(), (std::vector<std::string>{"j1", "j2", "j3", "j4"}));
  ASSERT_EQ(plant.uncontrolledJoints().size(), 2u);
  Plant fingers(inlineConfig("model:\n  mjcf: " + menagerieArm() + "\n  site: grasp\n  joints: [finger_left, j1]\n"));
  EXPECT_EQ(fingers.armJointNames(), (std::vector<std::string>{"finger_left", "j1"}));
}

// q0: the "home" keyframe by default, model.keyframe by name, model.q0 over both.
TEST(Plant, KeyframeSetsTheInitialState) {
  const std::string model = "model:\n  mjcf: " + menagerieArm() + "\n  site: grasp\n";
  Plant home(inlineConfig(model));
  EXPECT_EQ(home.initialKeyframe().name, "home");
  EXPECT_TRUE(home.armPositions().isApprox(Eigen::Vector4d(0.3, 0.9, -1.2, 0)));
  EXPECT_EQ(home.data()->qpos[4], 0.02);  // the fingers too
  EXPECT_EQ(home.data()->ctrl[4], 255);
  Plant reach(inlineConfig(model + "  keyframe: reach\n"));
  EXPECT_TRUE(reach.armPositions().isApprox(Eigen::Vector4d(-0.5, 0.5, -0.4, 0.2)));
  Plant q0(inlineConfig(model + "  q0: [0.1, 0.4, 0.2, 0.3]\n"));
  EXPECT_EQ(q0.initialKeyframe().id, -1);
  EXPECT_TRUE(q0.armPositions().isApprox(Eigen::Vector4d(0.1, 0.4, 0.2, 0.3)));
  Plant both(inlineConfig(model + "  keyframe: reach\n  q0: [0.1, 0.4, 0.2, 0.3]\n"));
  EXPECT_TRUE(both.armPositions().isApprox(Eigen::Vector4d(0.1, 0.4, 0.2, 0.3)));
  EXPECT_EQ(both.data()->qpos[4], 0.04);  // the keyframe's fingers
  try {
    Plant bad(inlineConfig(model + "  keyframe: rest\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("keyframe 'rest' not found; keyframes are: home, reach"), std::string::npos)
        << e.what();
  }
}

// URDF: no sites; the tool link is the end effector, its Jacobian that of the body point.
TEST(Plant, UrdfArmWithABodyEndEffector) {
  Plant plant(inlineConfig(
      "model:\n  urdf: ../mjcf/arm3.urdf\n  body: tool0\n  offset: [0, 0, 0.05]\n  q0: [0.2, 0.5, -1.0]\n"));
  EXPECT_EQ(plant.armJointNames(), (std::vector<std::string>{"yaw", "shoulder", "elbow"}));
  EXPECT_EQ(plant.siteId(), -1);
  const int tool = mj_name2id(plant.model(), mjOBJ_BODY, "tool0");
  const Eigen::Map<const Eigen::Vector3d> body_p(plant.data()->xpos + 3 * tool);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> body_R(plant.data()->xmat + 9 * tool);
  EXPECT_LT((plant.endEffector().p - (body_p + body_R * Eigen::Vector3d(0, 0, 0.05))).norm(), 1e-12);
  // Its position Jacobian against central differences.
  Matrix6Xd J;
  plant.jacobian(&J);
  const Eigen::VectorXd q = plant.armPositions();
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += 1e-6;
    qm[i] -= 1e-6;
    plant.setArmPositions(qp);
    const Eigen::Vector3d pp = plant.endEffector().p;
    plant.setArmPositions(qm);
    const Eigen::Vector3d pm = plant.endEffector().p;
    EXPECT_LT(((pp - pm) / 2e-6 - J.col(i).head<3>()).norm(), 1e-7) << i;
  }
  try {
    Plant nosite(inlineConfig("model:\n  urdf: ../mjcf/arm3.urdf\n  site: ee\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("set model.body"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tool0"), std::string::npos) << e.what();
  }
}

// A start outside a controlled joint's range is refused at check, naming the joint, the value,
// the range and where the value came from: model.q0 written in degrees (with the hint), a
// keyframe of the user's model in degrees, and a keyframe holding NaN.
TEST(Plant, AnInitialPositionOutsideItsRangeOrNotFiniteIsRefused) {
  const std::string arm = testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm);
  const std::string base = "model:\n  mjcf: " + arm + "\n  site: grasp\n";
  const auto errorOf = [&](const std::string& extra, const std::vector<std::string>& sets = {}) -> std::string {
    try {
      Plant plant(inlineConfig(base + extra, sets));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(errorOf(""), "(no error)");  // the home keyframe, inside every range
  const std::string degrees = errorOf("  q0: [17, 52, -69, 0]\n");
  EXPECT_NE(degrees.find("key 'model.q0': joint 'j1' starts at 17 rad, outside its range [-2.9, 2.9]"),
            std::string::npos)
      << degrees;
  EXPECT_NE(degrees.find("degrees? 17 deg is 0.29670597283903605 rad"), std::string::npos) << degrees;
  const std::string far = errorOf("  q0: [0.1, 3, 0, 0]\n");  // j2's range is [0.2, 2.5]
  EXPECT_NE(far.find("joint 'j2' starts at 3 rad, outside its range [0.2, 2.5]"), std::string::npos) << far;
  EXPECT_EQ(far.find("degrees?"), std::string::npos) << far;
  std::string model = testing::kMenagerieStyleArm;
  const std::string reach = "qpos=\"-0.5 0.5 -0.4 0.2 0.04 0.04\"";
  model.replace(model.find(reach), reach.size(), "qpos=\"-30 30 -25 10 0.04 0.04\"");
  const std::string keyed = testing::writeModelFile("keyed.xml", model);
  const std::string key = errorOf("", {"model.mjcf=" + keyed, "model.keyframe=reach"});
  EXPECT_NE(key.find("key 'model.keyframe': keyframe 'reach' of " + keyed + ": joint 'j1' starts at -30 rad"),
            std::string::npos)
      << key;
  model = testing::kMenagerieStyleArm;
  model.replace(model.find("qpos=\"0.3 0.9"), 13, "qpos=\"nan 0.9");
  const std::string nan_key = testing::writeModelFile("nan.xml", model);
  const std::string nan = errorOf("", {"model.mjcf=" + nan_key});
  // The model reader refuses it first, at the keyframe's line (MuJoCo would compile it).
  const std::string nan_line =
      std::to_string(std::count(model.begin(), model.begin() + static_cast<long>(model.find("nan 0.9")), '\n') + 1);
  EXPECT_NE(nan.find(nan_key + ":" + nan_line +
                     ": <key name='home'>: attribute 'qpos' = 'nan 0.9 -1.2 0 0.02 0.02': not finite"),
            std::string::npos)
      << nan;
}

// An arm on a body with a free joint (a hull the user forgot to declare) is not run as a fixed
// base in silence: check names the body and what to set; vehicle.type none, given, accepts it.
TEST(Plant, AnArmOnAFreeBodyWithoutAVehicleTypeIsRefused) {
  std::string model = testing::kMenagerieStyleArm;
  model.replace(model.find("<body name=\"base\" childclass=\"arm\">"), 35,
                "<body name=\"hull\" pos=\"0 0 1\"><freejoint/><geom type=\"box\" size=\".3 .2 .1\"/>"
                "<body name=\"base\" childclass=\"arm\">");
  model.replace(model.find("    </body>\n  </worldbody>"), 12, "    </body></body>\n");
  model.replace(model.find("<keyframe>"), model.find("</keyframe>") + 11 - model.find("<keyframe>"), "");
  const std::string path = testing::writeModelFile("hull_arm.xml", model);
  const std::string yaml = "model:\n  mjcf: " + path + "\n  site: grasp\n  q0: [0, 1, -1, 0]\n";
  try {
    Plant plant(inlineConfig(yaml));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("key 'vehicle.type' (default)"), std::string::npos) << m;
    EXPECT_NE(m.find("carried by body 'hull'"), std::string::npos) << m;
    EXPECT_NE(m.find("vehicle.body: hull"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(Plant(inlineConfig(yaml + "vehicle:\n  type: none\n")));
  const Plant floating(inlineConfig(yaml + "vehicle:\n  type: floating\n  body: hull\n"));
  EXPECT_EQ(floating.nnu(), 6);
}

// Without model.site and model.body a run uses the end effector `vmsim inspect MODEL` names
// (defaultEndEffector): the URDF's tool link, the Panda's flange. Both used to fail, looking
// for a site 'ee' the models do not have, while inspect named tool0 and flange.
TEST(Plant, DefaultEndEffectorIsTheOneInspectNames) {
  const Plant urdf(inlineConfig("model:\n  urdf: ../mjcf/arm3.urdf\n"));
  EXPECT_EQ(urdf.endEffectorSpec().describe(),
            "body 'tool0' (default: no sites; the body at the end of the longest chain (3 joints))");
  EXPECT_EQ(urdf.armJointNames(), (std::vector<std::string>{"yaw", "shoulder", "elbow"}));
  const Plant panda(inlineConfig("model:\n  mjcf: ../mjcf/panda.xml\n"));
  EXPECT_EQ(panda.siteId(), mj_name2id(panda.model(), mjOBJ_SITE, "flange"));
  EXPECT_EQ(panda.armDof(), 7) << "the fingers carry no site: not the chain";
  const LoadedModel lm = loadModelFile(testing::repoPath("mjcf/panda.xml"));
  const nlohmann::ordered_json report = modelReport(lm, "panda.xml");
  EXPECT_EQ(report["chain"]["end_effector"], "site 'flange'");
  EXPECT_EQ(report["chain"]["joints"].size(), 7u);
}

// environment.current with a slow variation: before every physics step the fluid model's
// medium velocity (mjOption.wind) is c(t) = current + current_amplitude sin(2 pi t / period),
// t the time of that step; without the keys the MJCF's wind is left alone.
TEST(Plant, CurrentIsTheMediumVelocityAndVariesAsStated) {
  Plant plant(shippedConfig("uvms_dynamic.yaml",
                            {"environment.current=[0.1, 0, -0.05]", "environment.current_amplitude=[0, 0.2, 0]",
                             "environment.current_period=2"}));
  EXPECT_EQ(plant.current(), Eigen::Vector3d(0.1, 0, -0.05));
  for (const double t : {0.3, 0.5, 1.2}) {
    plant.step(Eigen::VectorXd::Zero(plant.nzeta()), t - plant.data()->time);
    EXPECT_NEAR(plant.data()->time, t, 1e-12);
    const Eigen::Vector3d expected(0.1, 0.2 * std::sin(2 * M_PI * plant.data()->time / 2), -0.05);
    EXPECT_NEAR((plant.current() - expected).norm(), 0.0, 1e-15) << t;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(plant.model()->opt.wind[k], plant.current()[k]);
  }
  const Plant still(shippedConfig("uvms_dynamic.yaml"));
  EXPECT_FALSE(still.currentGiven());
  EXPECT_EQ(still.current(), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace vmsim
