// The reach bound of sim/arm_reach.h against the motion MuJoCo computes: over random poses and
// joint steps, no point rigidly attached to a geom (its centre, and its bounding sphere's
// points along the geom's axes) moves farther than sum_i R_i |dq_i|.
#include "sim/arm_reach.h"

#include <algorithm>
#include <cstring>
#include <random>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "tests/repo_path.h"

namespace vmsim {
namespace {

// The points of geom g watched by the test, world frame: its centre and centre +- rbound along
// each of its axes.
std::vector<Eigen::Vector3d> geomPoints(const mjModel* m, const mjData* d, int g) {
  const Eigen::Vector3d c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  std::vector<Eigen::Vector3d> pts{c};
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d axis(d->geom_xmat[9 * g + a], d->geom_xmat[9 * g + 3 + a], d->geom_xmat[9 * g + 6 + a]);
    pts.push_back(c + m->geom_rbound[g] * axis);
    pts.push_back(c - m->geom_rbound[g] * axis);
  }
  return pts;
}

// The largest (actual motion / bound) over random poses and steps of every joint (all the
// model's joints are hinges or slides and form the arm).
double worstRatio(mjModel* m, int trials) {
  std::vector<int> joints;
  for (int j = 0; j < m->njnt; ++j) joints.push_back(j);
  const std::vector<double> reach = armJointReach(m, joints);
  EXPECT_EQ(reach.size(), joints.size());
  if (reach.size() != joints.size()) return 1e9;
  mjData* d = mj_makeData(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> q(static_cast<size_t>(m->nq)), dq(q.size());
    for (int j = 0; j < m->njnt; ++j) {
      const double lo = m->jnt_limited[j] ? m->jnt_range[2 * j] : -3.0,
                   hi = m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : 3.0;
      q[j] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * u(rng) * 0.9;
      dq[j] = 0.05 * (hi - lo) * u(rng);
    }
    double bound = 0;
    for (int j = 0; j < m->njnt; ++j) bound += reach[j] * std::abs(dq[j]);
    std::copy(q.begin(), q.end(), d->qpos);
    mj_kinematics(m, d);
    std::vector<std::vector<Eigen::Vector3d>> before;
    for (int g = 0; g < m->ngeom; ++g) before.push_back(geomPoints(m, d, g));
    for (int j = 0; j < m->njnt; ++j) d->qpos[j] += dq[j];
    mj_kinematics(m, d);
    for (int g = 0; g < m->ngeom; ++g) {
      const std::vector<Eigen::Vector3d> after = geomPoints(m, d, g);
      for (size_t k = 0; k < after.size(); ++k) worst = std::max(worst, (after[k] - before[g][k]).norm() / bound);
    }
  }
  mj_deleteData(d);
  return worst;
}

// A model compiled from MJCF text (through MuJoCo's virtual file system); nullptr with *err set.
mjModel* modelFromText(const char* name, const char* xml, char* err, int err_size) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(std::strlen(xml))) != 0) return nullptr;
  std::memcpy(vfs.filedata[vfs.nfile - 1], xml, std::strlen(xml));
  mjModel* m = mj_loadXML(name, &vfs, err, err_size);
  mj_deleteVFS(&vfs);
  return m;
}

TEST(ArmReach, BoundsTheMotionOfTheShippedSevenJointArm) {
  char err[512] = "";
  mjModel* m = mj_loadXML(testing::repoPath("mjcf/arm7.xml").c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  const double worst = worstRatio(m, 300);
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(worst, 0.2);  // a bound, not a wild one
  mj_deleteModel(m);
}

// A user's arm written as Menagerie models are: default classes, joints whose anchors are off
// their bodies' origins, offset geoms, a prismatic joint with its range.
TEST(ArmReach, BoundsTheMotionOfAUserArmWithOffsetAnchorsAndASlide) {
  const char* xml = R"(<mujoco model="user_arm">
  <compiler autolimits="true"/>
  <default>
    <default class="link"><geom type="capsule" size="0.03"/></default>
    <default class="hinge"><joint type="hinge" axis="0 1 0" range="-2 2"/></default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <joint name="j1" class="hinge" pos="0.05 0 0" axis="0 0 1"/>
      <geom class="link" fromto="0 0 0 0 0 0.3"/>
      <body name="upper" pos="0 0.02 0.3">
        <joint name="j2" class="hinge" pos="0 0 0.08"/>
        <geom class="link" fromto="0 0 0 0.35 0 0"/>
        <body name="slider" pos="0.35 0 0">
          <joint name="j3" type="slide" axis="1 0 0" range="0 0.2"/>
          <geom type="box" size="0.04 0.02 0.02" pos="0.05 0 0"/>
          <body name="wrist" pos="0.1 0 0">
            <joint name="j4" class="hinge" pos="0.03 0 0.02" axis="1 0 0"/>
            <geom type="sphere" size="0.04" pos="0.06 0.01 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";
  char err[512] = "";
  mjModel* m = modelFromText("user_arm.xml", xml, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  EXPECT_LE(worstRatio(m, 500), 1.0);
  mj_deleteModel(m);
}

TEST(ArmReach, NoBoundForAFreeJoint) {
  const char* xml = R"(<mujoco><worldbody><body><freejoint/><geom size="0.1"/><body pos="0.2 0 0"><joint name="h"/>)"
                    R"(<geom size="0.05"/></body></body></worldbody></mujoco>)";
  char err[512] = "";
  mjModel* m = modelFromText("free.xml", xml, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  EXPECT_TRUE(armJointReach(m, {1}).empty() == false);  // the hinge alone: its subtree has no free joint
  EXPECT_TRUE(armJointReach(m, {0, 1}).empty());        // the free joint itself is no arm joint
  mj_deleteModel(m);
}

}  // namespace
}  // namespace vmsim
