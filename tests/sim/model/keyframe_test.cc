#include "sim/model/keyframe.h"

#include <gtest/gtest.h>

#include "core/config/config_error.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

TEST(Keyframe, HomeIsTheDefaultOnlyWithoutQ0AndANamedKeyframeWins) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  const mjModel* m = lm.model.get();
  EXPECT_EQ(chooseKeyframe(m, "", false).name, "home");
  EXPECT_EQ(chooseKeyframe(m, "", true).id, -1);
  const InitialKeyframe reach = chooseKeyframe(m, "reach", true);
  EXPECT_EQ(reach.id, 1);
  EXPECT_EQ(reach.source, "model.keyframe");
  try {
    chooseKeyframe(m, "rest", false);
    FAIL();
  } catch (const KeyError& e) {
    EXPECT_EQ(e.key(), "model.keyframe");
    EXPECT_NE(std::string(e.what()).find("keyframes are: home, reach"), std::string::npos) << e.what();
  }
}

TEST(Keyframe, ApplyingSetsQposAndCtrlOfTheKeyframe) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  const mjModel* m = lm.model.get();
  mjData* d = mj_makeData(m);
  applyKeyframe(m, d, chooseKeyframe(m, "reach", false));
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], m->key_qpos[m->nq + i]);
  EXPECT_EQ(d->ctrl[4], 255);
  mj_deleteData(d);
}

}  // namespace
}  // namespace vmsim
