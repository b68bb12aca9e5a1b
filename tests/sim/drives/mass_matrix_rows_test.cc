// MassMatrixRows against MuJoCo's own mj_mulM (to rounding: 1e-12 of the row's scale), on the
// shipped vehicle-manipulator models and on a model written here the way users write theirs:
// default classes, a free-floating base with two branches, ball, slide and hinge joints, and a
// body of axis-aligned slides (MuJoCo's "simple" DOFs, which mj_mulM treats apart).
#include "sim/drives/mass_matrix_rows.h"

#include <cmath>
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

// Random positions (quaternions normalised), M at that state, then every row and two subsets
// of rows against mj_mulM, for vectors with exact zeros among their entries. The scale of row
// i is sum_j |M_ij v_j| (what rounding is relative to).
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
      x = r < -0.5 ? 0.0 : 10 * r;  // some exact zeros
    }
    if (trial % 5 == 0) std::fill(v.begin(), v.end(), 0.0);
    mj_mulM(m, d.get(), full.data(), v.data());
    std::vector<mjtNum> abs_v(v.size()), scale(v.size());
    for (size_t i = 0; i < v.size(); ++i) abs_v[i] = std::fabs(v[i]);
    std::vector<mjtNum> abs_m(static_cast<size_t>(m->nM));
    for (int i = 0; i < m->nM; ++i) abs_m[static_cast<size_t>(i)] = std::fabs(d->qM[i]);
    {
      // |M| |v| with mj_mulM on |M|: every term of row i in absolute value
      std::vector<mjtNum> saved(d->qM, d->qM + m->nM);
      std::copy(abs_m.begin(), abs_m.end(), d->qM);
      mj_mulM(m, d.get(), scale.data(), abs_v.data());
      std::copy(saved.begin(), saved.end(), d->qM);
    }
    for (const auto* set : {&all, &front, &tail}) {
      const MassMatrixRows& rows = set == &all ? rows_all : set == &front ? rows_front : rows_tail;
      rows.multiply(d.get(), v.data(), part.data());
      for (size_t r = 0; r < set->size(); ++r) {
        const int dof = (*set)[r];
        const size_t i = static_cast<size_t>(dof);
        ASSERT_NEAR(part[r], full[i], 1e-12 * scale[i] + 1e-300)
            << m->nv << " DOFs, trial " << trial << ", row " << dof << ": " << part[r] << " vs mj_mulM " << full[i];
      }
    }
  }
}

TEST(MassMatrixRows, EqualsMjMulMOnTheShippedModels) {
  for (const char* file :
       {"mjcf/uvms.xml", "mjcf/uvms_panda.xml", "mjcf/arm7.xml", "mjcf/wheeled_arm.xml", "mjcf/panda.xml"}) {
    SCOPED_TRACE(file);
    const ModelPtr m = loadMjcfFile(testing::repoPath(file));
    expectRowsAsMulM(m.get(), 7);
  }
}

TEST(MassMatrixRows, EqualsMjMulMOnABranchedModelWithSimpleDofs) {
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
