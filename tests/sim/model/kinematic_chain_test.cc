#include "sim/model/kinematic_chain.h"

#include <gtest/gtest.h>

#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

std::vector<std::string> names(const mjModel* m, const std::vector<int>& joints) {
  std::vector<std::string> out;
  for (int j : joints) out.push_back(jointName(m, j));
  return out;
}

// The gripper's finger slides hang off the hand, beside the path to the grasp site's body.
TEST(KinematicChain, PathToTheHandExcludesTheFingers) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  const mjModel* m = lm.model.get();
  const int hand = mj_name2id(m, mjOBJ_BODY, "hand");
  const std::vector<int> chain = chainJoints(m, 0, hand);
  EXPECT_EQ(names(m, chain), (std::vector<std::string>{"j1", "j2", "j3", "j4"}));
  EXPECT_EQ(names(m, jointsOffChain(m, chain, {})), (std::vector<std::string>{"finger_left", "finger_right"}));
  // A finger as the tip: its own slide is on the path.
  EXPECT_EQ(chainJoints(m, 0, mj_name2id(m, mjOBJ_BODY, "finger_right")).size(), 5u);
}

TEST(KinematicChain, ChainFromAnIntermediateBodyAndATipOutsideIt) {
  const LoadedModel lm = loadModelFile(testing::writeModelFile("arm.xml", testing::kMenagerieStyleArm));
  const mjModel* m = lm.model.get();
  const int l2 = mj_name2id(m, mjOBJ_BODY, "l2"), hand = mj_name2id(m, mjOBJ_BODY, "hand");
  EXPECT_EQ(names(m, chainJoints(m, l2, hand)), (std::vector<std::string>{"j3", "j4"}));
  EXPECT_THROW(chainJoints(m, hand, l2), std::invalid_argument);
}

// Chain order follows the tree, not the order joints are declared across branches: a
// second arm declared first does not enter the chain of the first.
TEST(KinematicChain, ASecondBranchIsNotPartOfTheChain) {
  const std::string xml =
      "<mujoco><worldbody>"
      "<body name=\"left\"><joint name=\"l1\"/><geom size=\".1\"/><body><joint name=\"l2\"/><geom "
      "size=\".1\"/></body></body>"
      "<body name=\"right\"><joint name=\"r1\"/><geom size=\".1\"/><body name=\"rtip\"><joint name=\"r2\" "
      "type=\"slide\"/>"
      "<geom size=\".1\"/></body></body></worldbody></mujoco>";
  const LoadedModel lm = loadModelFile(testing::writeModelFile("two.xml", xml));
  const mjModel* m = lm.model.get();
  EXPECT_EQ(names(m, chainJoints(m, 0, mj_name2id(m, mjOBJ_BODY, "rtip"))), (std::vector<std::string>{"r1", "r2"}));
}

}  // namespace
}  // namespace vmsim
