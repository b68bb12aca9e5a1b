// The MuJoCo plant against the DH model: mj_jacSite on the shipped MJCF (and on MJCF that
// vmsim generates from DH tables) equals the seeds' DH Jacobian, and the site pose equals
// DH forward kinematics, at random configurations.
#include "sim/plant.h"

#include <random>

#include <gtest/gtest.h>

#include "core/geometric_jacobian.h"
#include "sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::repoPath;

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
    for (int i = 0; i < chain.dof(); ++i) q[i] = chain.rows()[static_cast<size_t>(i)].type == JointType::Prismatic ? 0.2 * qd(rng) : qd(rng);
    plant->setArmPositions(q);
    Matrix6Xd J_mj;
    plant->jacobian(&J_mj);
    const Matrix6Xd J_dh = geometricJacobian(chain, q);
    EXPECT_LT((J_mj - J_dh).cwiseAbs().maxCoeff(), 1e-9) << "q = " << q.transpose() << "\nMuJoCo\n" << J_mj << "\nDH\n" << J_dh;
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
  const std::string e1 = message("<mujoco><worldbody><body><joint type='hinge' range='0 1'/></body></worldbody></mujoco>", "x.xml");
  EXPECT_NE(e1.find("x.xml: cannot load MJCF"), std::string::npos) << e1;
  EXPECT_NE(e1.find("limited"), std::string::npos) << e1;
  const std::string e2 = message("<mujoco><bogus/></mujoco>", "bogus.xml");
  EXPECT_NE(e2.find("bogus.xml: cannot load MJCF"), std::string::npos) << e2;
  EXPECT_THROW(loadMjcfFile("/nonexistent/model.xml"), std::runtime_error);
}

}  // namespace
}  // namespace vmsim
