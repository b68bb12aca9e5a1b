// The library arms written here (mjcf/panda.xml, mjcf/ur5e.xml) have exactly the kinematics
// of their makers' published DH tables (mjcf/panda_dh.yaml: modified DH; mjcf/ur5e_dh.yaml:
// standard DH): MuJoCo's mj_jacSite and site pose at the flange equal the DH Jacobian and
// forward kinematics at random configurations inside the joint ranges.
#include <random>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/config/config.h"
#include "core/kinematics/geometric_jacobian.h"
#include "sim/model/keyframe.h"
#include "sim/model/kinematic_chain.h"
#include "sim/model/model_file.h"

namespace vmsim {
namespace {

std::string repo(const std::string& rel) { return std::string(VMSIM_SOURCE_DIR) + "/" + rel; }

DhChain chainFromFile(const std::string& rel, const Eigen::Isometry3d& tool) {
  const YAML::Node file = YAML::LoadFile(repo(rel));
  return DhChain(parseDhRows(file["joints"], rel), Eigen::Isometry3d::Identity(), tool, parseDhConvention(file, rel));
}

void expectModelMatchesDh(const std::string& model_rel, const DhChain& chain, unsigned seed) {
  const LoadedModel lm = loadModelFile(repo(model_rel));
  const mjModel* m = lm.model.get();
  const int site = mj_name2id(m, mjOBJ_SITE, "flange");
  ASSERT_GE(site, 0);
  const std::vector<int> joints = chainJoints(m, 0, m->site_bodyid[site]);
  ASSERT_EQ(static_cast<int>(joints.size()), chain.dof());
  mjData* d = mj_makeData(m);
  std::mt19937 rng(seed);
  std::vector<mjtNum> jp(3 * m->nv), jr(3 * m->nv);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const int j = joints[static_cast<size_t>(i)];
      EXPECT_EQ(m->jnt_limited[j], 1) << jointName(m, j);
      std::uniform_real_distribution<double> in(m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      q[i] = in(rng);
      d->qpos[m->jnt_qposadr[j]] = q[i];
    }
    mj_forward(m, d);
    mj_jacSite(m, d, jp.data(), jr.data(), site);
    const Matrix6Xd J = geometricJacobian(chain, q);
    for (int i = 0; i < chain.dof(); ++i) {
      const int dof = m->jnt_dofadr[joints[static_cast<size_t>(i)]];
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(jp[static_cast<size_t>(r * m->nv + dof)], J(r, i), 1e-9) << model_rel << " q = " << q.transpose();
        EXPECT_NEAR(jr[static_cast<size_t>(r * m->nv + dof)], J(3 + r, i), 1e-9);
      }
    }
    const Eigen::Isometry3d T = chain.forward(q);
    const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    EXPECT_LT((p - T.translation()).norm(), 1e-9);
    EXPECT_LT((R - T.linear()).norm(), 1e-9);
  }
  mj_deleteData(d);
}

TEST(LibraryArms, PandaMjcfHasFrankasModifiedDhKinematics) {
  const DhChain panda = chainFromFile("mjcf/panda_dh.yaml", Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.107)));
  EXPECT_EQ(panda.convention(), DhConvention::Modified);
  EXPECT_LT((panda.forward(Eigen::VectorXd::Zero(7)).translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12);
  expectModelMatchesDh("mjcf/panda.xml", panda, 3);
}

TEST(LibraryArms, Ur5eMjcfHasUniversalRobotsDhKinematics) {
  const DhChain ur5e = chainFromFile("mjcf/ur5e_dh.yaml", Eigen::Isometry3d::Identity());
  EXPECT_EQ(ur5e.convention(), DhConvention::Standard);
  expectModelMatchesDh("mjcf/ur5e.xml", ur5e, 4);
}

// Franka's ranges: qpos0 = 0 is outside joint4's [-3.0718, -0.0698]; "home" is inside
// every range, and its ctrl holds the servos there.
TEST(LibraryArms, PandaHomeKeyframeIsInsideTheRangesAndTheFingersAreOffTheChain) {
  const LoadedModel lm = loadModelFile(repo("mjcf/panda.xml"));
  const mjModel* m = lm.model.get();
  EXPECT_TRUE(lm.warnings.empty());
  const InitialKeyframe home = chooseKeyframe(m, "", false);
  ASSERT_EQ(home.name, "home");
  for (int j = 0; j < m->njnt; ++j) {
    const double q = m->key_qpos[m->nq * home.id + m->jnt_qposadr[j]];
    EXPECT_GE(q, m->jnt_range[2 * j] - 1e-9) << jointName(m, j);
    EXPECT_LE(q, m->jnt_range[2 * j + 1] + 1e-9) << jointName(m, j);
  }
  const int j4 = mj_name2id(m, mjOBJ_JOINT, "joint4");
  EXPECT_GT(m->qpos0[m->jnt_qposadr[j4]], m->jnt_range[2 * j4 + 1]);
  const std::vector<int> chain = chainJoints(m, 0, m->site_bodyid[mj_name2id(m, mjOBJ_SITE, "tcp")]);
  EXPECT_EQ(jointList(m, chain), "joint1, joint2, joint3, joint4, joint5, joint6, joint7");
}

}  // namespace
}  // namespace vmsim
