// MassMatrixRows against MuJoCo's own mj_mulM, bit for bit (signed zeros included), on the
// shipped vehicle-manipulator models and on a model written here the way users write theirs:
// default classes, a free-floating base with two branches, ball, slide and hinge joints, and a
// body of axis-aligned slides (MuJoCo's "simple" DOFs, which mj_mulM treats apart).
#include "sim/drives/mass_matrix_rows.h"

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/model/mujoco_model.h"
#include "tests/repo_path.h"

namespace vmsim {
namespace {

const char* kBranchedModel = R"(<mujoco model="branched">
  <default>
    <joint damping="0.5" armature="0.01"/>
    <geom type="capsule" size="0.04" density="800"/>
    <default class="link"><geom fromto="0 0 0 0 0 0.3"/></default>
  </default>
  <worldbody>
    <body name="gantry" pos="1 0 0">
      <joint name="gx" type="slide" axis="1 0 0"/>
      <joint name="gy" type="slide" axis="0 1 0"/>
      <geom type="box" size="0.1 0.1 0.1"/>
    </body>
    <body name="base" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.3 0.2 0.1"/>
      <body name="left" pos="0 0.2 0" childclass="link">
        <joint name="l1" type="ball"/>
        <geom/>
        <body name="left2" pos="0 0 0.3" childclass="link">
          <joint name="l2" type="hinge" axis="0 1 0"/>
          <geom/>
        </body>
      </body>
      <body name="right" pos="0 -0.2 0" childclass="link">
        <joint name="r1" type="hinge" axis="1 0 0"/>
        <geom/>
        <body name="right2" pos="0 0 0.3" childclass="link">
          <joint name="r2" type="slide" axis="0 0 1"/>
          <joint name="r3" type="hinge" axis="0 1 0"/>
          <geom/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random positions (quaternions normalised), M at that state, then every row and two subsets
// of rows against mj_mulM for vectors with zeros of both signs.
void expectRowsAsMulM(const mjModel* m, unsigned seed) {
  DataPtr d(mj_makeData(m));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<int> all(static_cast<size_t>(m->nv));
  for (int i = 0; i < m->nv; ++i) all[static_cast<size_t>(i)] = i;
  std::vector<int> front(all.begin(), all.begin() + m->nv / 2), tail(all.begin() + m->nv / 2, all.end());
  const MassMatrixRows rows_all(m, all), rows_front(m, front), rows_tail(m, tail);
  std::vector<mjtNum> v(static_cast<size_t>(m->nv)), full(v.size()), part(v.size());
  for (int trial = 0; trial < 50; ++trial) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i] + 0.7 * u(rng);
    mj_normalizeQuat(m, d->qpos);
    mj_step1(m, d.get());  // M at this state, as the drives find it
    for (mjtNum& x : v) {
      const double r = u(rng);
      x = r < -0.6 ? 0.0 : r < -0.3 ? -0.0 : 10 * r;  // some exact zeros, +0 and -0
    }
    if (trial % 5 == 0) std::fill(v.begin(), v.end(), trial % 10 == 0 ? 0.0 : -0.0);
    mj_mulM(m, d.get(), full.data(), v.data());
    for (const auto* set : {&all, &front, &tail}) {
      const MassMatrixRows& rows = set == &all ? rows_all : set == &front ? rows_front : rows_tail;
      rows.multiply(d.get(), v.data(), part.data());
      for (size_t r = 0; r < set->size(); ++r) {
        const int dof = (*set)[r];
        ASSERT_TRUE(sameBits(part[r], full[static_cast<size_t>(dof)]))
            << m->nv << " DOFs, trial " << trial << ", row " << dof << ": " << part[r] << " vs mj_mulM "
            << full[static_cast<size_t>(dof)];
      }
    }
  }
}

TEST(MassMatrixRows, EqualsMjMulMBitForBitOnTheShippedModels) {
  for (const char* file : {"mjcf/uvms.xml", "mjcf/uvms_panda.xml", "mjcf/arm7.xml", "mjcf/wheeled_arm.xml", "mjcf/panda.xml"}) {
    SCOPED_TRACE(file);
    const ModelPtr m = loadMjcfFile(testing::repoPath(file));
    expectRowsAsMulM(m.get(), 7);
  }
}

TEST(MassMatrixRows, EqualsMjMulMBitForBitOnABranchedModelWithSimpleDofs) {
  const ModelPtr m = loadMjcfString(kBranchedModel, "branched.xml");
  int simple = 0;
  for (int i = 0; i < m->nv; ++i) simple += m->dof_simplenum[i] != 0;
  ASSERT_GT(simple, 0) << "the gantry's slides should be simple DOFs, so that mj_mulM's simple branch is tested";
  ASSERT_LT(simple, m->nv);
  expectRowsAsMulM(m.get(), 11);
}

TEST(MassMatrixRows, RejectsADofOutsideTheModel) {
  const ModelPtr m = loadMjcfString(kBranchedModel, "branched.xml");
  EXPECT_THROW(MassMatrixRows(m.get(), {m->nv}), std::invalid_argument);
  EXPECT_THROW(MassMatrixRows(m.get(), {-1}), std::invalid_argument);
}

}  // namespace
}  // namespace vmsim
