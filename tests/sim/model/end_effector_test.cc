// A body end effector (model.body + model.offset) has the Jacobian of its point: finite
// differences of its position, and the same columns as a site placed at that point.
#include "sim/model/end_effector.h"

#include <gtest/gtest.h>

#include "core/config/config_error.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

TEST(EndEffector, BodyWithOffsetHasTheJacobianOfASiteAtThatPoint) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  const mjModel* m = lm.model.get();
  EndEffectorSpec body_spec;
  body_spec.body = "hand";
  body_spec.offset = Eigen::Vector3d(0.08, 0, 0);  // where site "grasp" is
  const EndEffector body(m, body_spec);
  EndEffectorSpec site_spec;
  site_spec.site = "grasp";
  site_spec.site_given = true;
  const EndEffector site(m, site_spec);
  EXPECT_EQ(body.bodyId(), site.bodyId());
  mjData* d = mj_makeData(m);
  const double q[4] = {0.3, 1.1, -0.7, 0.5};
  for (int i = 0; i < 4; ++i) d->qpos[i] = q[i];
  mj_forward(m, d);
  std::vector<mjtNum> jp(3 * m->nv), jr(3 * m->nv), sp(3 * m->nv), sr(3 * m->nv);
  body.jacobian(m, d, jp.data(), jr.data());
  site.jacobian(m, d, sp.data(), sr.data());
  for (int k = 0; k < 3 * m->nv; ++k) {
    EXPECT_NEAR(jp[k], sp[k], 1e-12);
    EXPECT_NEAR(jr[k], sr[k], 1e-12);
  }
  EXPECT_LT((body.frame(d).p - site.frame(d).p).norm(), 1e-12);
  // Finite differences of the body point along each arm joint.
  const double h = 1e-6;
  for (int j = 0; j < 4; ++j) {
    d->qpos[j] = q[j] + h;
    mj_kinematics(m, d);
    const Eigen::Vector3d pp = body.frame(d).p;
    d->qpos[j] = q[j] - h;
    mj_kinematics(m, d);
    const Eigen::Vector3d pm = body.frame(d).p;
    d->qpos[j] = q[j];
    const Eigen::Vector3d fd = (pp - pm) / (2 * h);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(jp[static_cast<size_t>(r * m->nv + j)], fd[r], 1e-7);
  }
  mj_deleteData(d);
  EXPECT_EQ(body.describe(), "body 'hand' + [0.08 0 0] m");
}

TEST(EndEffector, ModelWithoutSitesSaysToUseABody) {
  const LoadedModel lm =
      loadModelFile(testing::writeModelFile("nosite.xml",
                                            "<mujoco><worldbody><body name=\"link\"><joint/><geom size=\".1\"/><body "
                                            "name=\"tool0\"/></body></worldbody></mujoco>"));
  EndEffectorSpec ee;
  ee.site_given = true;  // model.site: ee, given explicitly
  try {
    EndEffector(lm.model.get(), ee);
    FAIL();
  } catch (const KeyError& e) {
    EXPECT_EQ(e.key(), "model.site");
    const std::string what = e.what();
    EXPECT_NE(what.find("sites are: (none)"), std::string::npos) << what;
    EXPECT_NE(what.find("set model.body"), std::string::npos) << what;
    EXPECT_NE(what.find("link, tool0"), std::string::npos) << what;
  }
  EndEffectorSpec spec;
  spec.body = "nope";
  EXPECT_THROW(EndEffector(lm.model.get(), spec), KeyError);
}

// The default end effector (no model.site, no model.body): "ee", else the site at the end of
// the longest chain (not a finger: the fingers' joints lead to no site), else the deepest body.
TEST(EndEffector, DefaultIsEeElseTheSiteElseTheBodyAtTheEndOfTheLongestChain) {
  const std::string arm = testing::kMenagerieStyleArm;  // site "grasp" on the hand; fingers without sites
  const LoadedModel with_site = loadModelFile(testing::writeModelFile("arm.xml", arm));
  const mjModel* m = with_site.model.get();
  const DefaultEndEffector d = defaultEndEffector(m);
  EXPECT_EQ(d.site, mj_name2id(m, mjOBJ_SITE, "grasp"));
  const EndEffector ee(m, EndEffectorSpec{});
  EXPECT_EQ(ee.siteId(), d.site);
  EXPECT_EQ(ee.describe(), "site 'grasp' (default: no site 'ee'; the site at the end of the longest chain (4 joints))");

  std::string named_ee = arm;
  named_ee.replace(named_ee.find("name=\"grasp\""), 12, "name=\"ee\"");
  const LoadedModel with_ee = loadModelFile(testing::writeModelFile("ee.xml", named_ee));
  EXPECT_EQ(EndEffector(with_ee.model.get(), EndEffectorSpec{}).describe(), "site 'ee'");
  EXPECT_TRUE(defaultEndEffector(with_ee.model.get()).rule.empty());

  const LoadedModel nosite =
      loadModelFile(testing::writeModelFile("nosite.xml",
                                            "<mujoco><worldbody><body name=\"link\"><joint/><geom size=\".1\"/><body "
                                            "name=\"tool0\"/></body></worldbody></mujoco>"));
  const EndEffector body(nosite.model.get(), EndEffectorSpec{});
  EXPECT_EQ(body.siteId(), -1);
  EXPECT_EQ(body.bodyId(), mj_name2id(nosite.model.get(), mjOBJ_BODY, "tool0")) << "ties: the later, deeper body";
}

// A misspelt site or body is answered with the nearest name.
TEST(EndEffector, MisspeltNamesSuggestTheNearest) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  EndEffectorSpec site;
  site.site = "grsap";
  site.site_given = true;
  try {
    EndEffector(lm.model.get(), site);
    FAIL();
  } catch (const KeyError& e) {
    EXPECT_NE(std::string(e.what()).find("(did you mean 'grasp'?)"), std::string::npos) << e.what();
  }
  EndEffectorSpec body;
  body.body = "hadn";
  try {
    EndEffector(lm.model.get(), body);
    FAIL();
  } catch (const KeyError& e) {
    EXPECT_NE(std::string(e.what()).find("(did you mean 'hand'?)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vmsim
