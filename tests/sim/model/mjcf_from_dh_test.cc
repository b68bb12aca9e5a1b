// The MJCF generated from a DH table: names are data, never markup (a name holding quotes
// cannot add attributes or elements to the model).
#include "sim/model/mjcf_from_dh.h"

#include <gtest/gtest.h>

#include "sim/model/mujoco_model.h"

namespace vmsim {
namespace {

TEST(MjcfFromDh, NamesAreEscapedSoTheyCannotAddAttributes) {
  // The audit's injection: without escaping this joint gets range="0 0.001" limited="true".
  const std::string joint = "j1\" range=\"0 0.001\" limited=\"true";
  const std::string model = "m\"><worldbody/><x a=\"&<'";
  DhRow row;
  row.a = 0.5;
  row.name = joint;
  DhMjcfOptions o;
  o.model_name = model;
  const ModelPtr m = loadMjcfString(mjcfFromDh({row, DhRow{}}, o), "injection");
  ASSERT_EQ(m->njnt, 2);
  EXPECT_EQ(std::string(mj_id2name(m.get(), mjOBJ_JOINT, 0)), joint);
  EXPECT_EQ(m->jnt_limited[0], 0);
  EXPECT_EQ(m->jnt_range[1], 0.0);          // no range attribute reached the joint
  EXPECT_EQ(std::string(m->names), model);  // the model's name is the first of names
  EXPECT_EQ(std::string(mj_id2name(m.get(), mjOBJ_JOINT, 1)), "joint2");
}

// kMaxDhRows is MuJoCo's limit, not a guess: a chain of 96 rows loads, one of 97 does not.
TEST(MjcfFromDh, KMaxDhRowsIsTheLongestChainMujocoParses) {
  DhRow row;
  row.a = 0.01;
  const std::vector<DhRow> longest(static_cast<size_t>(kMaxDhRows), row);
  EXPECT_EQ(loadMjcfString(mjcfFromDh(longest), "96 rows")->njnt, kMaxDhRows);
  std::vector<DhRow> one_more = longest;
  one_more.push_back(row);
  EXPECT_THROW(loadMjcfString(mjcfFromDh(one_more), "97 rows"), std::runtime_error);
}

}  // namespace
}  // namespace vmsim
