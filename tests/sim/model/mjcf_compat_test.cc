// The newer-MJCF rewrite table, one test per attribute: where MuJoCo 2.2.2 has an
// equivalent the model loads and MuJoCo's compiled numbers are the equivalent ones; where it
// has none, the error names the file, line, element and what to change.
#include "sim/model/mjcf_compat.h"

#include <gtest/gtest.h>

#include "core/config/config_schema.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

using testing::writeModelFile;

// One hinge joint "j" in a body, with `extra` inside <mujoco> and `joint_attrs` on the joint.
std::string oneJointModel(const std::string& extra, const std::string& joint_attrs = "",
                          const std::string& body_attrs = "") {
  return "<mujoco>\n" + extra + "\n<worldbody>\n<body name=\"b\" " + body_attrs + ">\n<joint name=\"j\" " +
         joint_attrs + "/>\n<geom size=\".1\"/>\n</body>\n</worldbody>\n</mujoco>\n";
}

std::string refusal(const std::string& text) {
  try {
    loadModelFile(writeModelFile("model.xml", text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& text, const std::string& where, const std::string& what) {
  const std::string e = refusal(text);
  EXPECT_NE(e.find("model.xml:" + where), std::string::npos) << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
  EXPECT_NE(e.find("no equivalent"), std::string::npos) << e;
}

TEST(MjcfCompat, ImplicitfastBecomesImplicit) {
  const LoadedModel lm =
      loadModelFile(writeModelFile("model.xml", oneJointModel("<option integrator=\"implicitfast\"/>")));
  EXPECT_EQ(lm.model->opt.integrator, mjINT_IMPLICIT);
  EXPECT_EQ(lm.warnings.size(), 1u);
}

// force = kp (ctrl - q) - kv qdot: gain kp, bias [0, -kp, -kv].
TEST(MjcfCompat, PositionKvBecomesGeneralWithTheSameForce) {
  const LoadedModel lm = loadModelFile(
      writeModelFile("model.xml", oneJointModel("<actuator><position name=\"p\" joint=\"j\" kp=\"50\" kv=\"5\" "
                                                "ctrllimited=\"true\" ctrlrange=\"-1 1\"/></actuator>")));
  const mjModel* m = lm.model.get();
  ASSERT_EQ(m->nu, 1);
  EXPECT_EQ(m->actuator_gainprm[0], 50);
  EXPECT_EQ(m->actuator_biasprm[0], 0);
  EXPECT_EQ(m->actuator_biasprm[1], -50);
  EXPECT_EQ(m->actuator_biasprm[2], -5);
  EXPECT_EQ(m->actuator_biastype[0], mjBIAS_AFFINE);
  EXPECT_EQ(m->actuator_ctrllimited[0], 1);
  // MuJoCo's own force at q = 0.2, qdot = 0.3, ctrl = 0.5: 50 (0.5 - 0.2) - 5 0.3.
  mjData* d = mj_makeData(m);
  d->qpos[0] = 0.2;
  d->qvel[0] = 0.3;
  d->ctrl[0] = 0.5;
  mj_forward(m, d);
  EXPECT_NEAR(d->actuator_force[0], 50 * 0.3 - 5 * 0.3, 1e-12);
  mj_deleteData(d);
}

TEST(MjcfCompat, PositionKvInADefaultClassReachesTheActuatorsOfThatClass) {
  const LoadedModel lm = loadModelFile(writeModelFile(
      "model.xml",
      oneJointModel("<default><default class=\"servo\"><position kp=\"30\" kv=\"3\"/></default></default>\n"
                    "<actuator><position class=\"servo\" joint=\"j\"/><position class=\"servo\" joint=\"j\" "
                    "kp=\"60\"/></actuator>")));
  const mjModel* m = lm.model.get();
  ASSERT_EQ(m->nu, 2);
  EXPECT_EQ(m->actuator_gainprm[0], 30);
  EXPECT_EQ(m->actuator_biasprm[2], -3);
  EXPECT_EQ(m->actuator_gainprm[mjNGAIN], 60);
  EXPECT_EQ(m->actuator_biasprm[mjNBIAS + 1], -60);
  EXPECT_EQ(m->actuator_biasprm[mjNBIAS + 2], -3);
  EXPECT_EQ(lm.warnings.size(), 1u) << "one warning per rule and file";
}

TEST(MjcfCompat, RangesWithoutLimitedGetAutolimits) {
  const LoadedModel lm = loadModelFile(writeModelFile(
      "model.xml",
      oneJointModel("<compiler angle=\"radian\"/><actuator><motor joint=\"j\" ctrlrange=\"-2 2\"/></actuator>",
                    "range=\"-1 1.5\"")));
  const mjModel* m = lm.model.get();
  EXPECT_EQ(m->jnt_limited[0], 1);
  EXPECT_EQ(m->jnt_range[1], 1.5);
  EXPECT_EQ(m->actuator_ctrllimited[0], 1);
  ASSERT_EQ(lm.warnings.size(), 1u);
  EXPECT_NE(lm.warnings[0].find("autolimits"), std::string::npos);
}

// autolimits="false" given explicitly is the model's choice: 2.2.2 then refuses a range
// without limited, and the error is MuJoCo's own with the file and line.
TEST(MjcfCompat, ExplicitAutolimitsFalseIsLeftToMujoco) {
  const std::string e = refusal(oneJointModel("<compiler autolimits=\"false\"/>", "range=\"-1 1\""));
  EXPECT_NE(e.find("model.xml: MuJoCo 2.2.2 cannot load the MJCF model: Error: joint has `range` but not `limited`"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("line = 5"), std::string::npos) << e;
}

TEST(MjcfCompat, CameraResolutionAndIntrinsicsAreDropped) {
  const LoadedModel lm =
      loadModelFile(writeModelFile("model.xml",
                                   "<mujoco>\n<worldbody>\n<camera name=\"c\" fovy=\"50\" resolution=\"640 480\" "
                                   "sensorsize=\"1 1\"/>\n</worldbody>\n</mujoco>\n"));
  EXPECT_EQ(lm.model->ncam, 1);
  EXPECT_NEAR(lm.model->cam_fovy[0], 50, 1e-12);
  EXPECT_EQ(lm.warnings.size(), 1u);
}

TEST(MjcfCompat, AssetdirBecomesMeshdirAndTexturedir) {
  XmlFile f = parseXmlText("<mujoco>\n<compiler assetdir=\"assets\" meshdir=\"meshes\"/>\n</mujoco>\n", "model.xml");
  std::vector<std::string> warnings;
  rewriteForMujoco222({&f}, &warnings);
  const tinyxml2::XMLElement* c = f.doc->RootElement()->FirstChildElement("compiler");
  EXPECT_STREQ(c->Attribute("meshdir"), "meshes");
  EXPECT_STREQ(c->Attribute("texturedir"), "assets");
  EXPECT_EQ(c->Attribute("assetdir"), nullptr);
  EXPECT_TRUE(f.changed);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(MjcfCompat, FreejointAlignFalseIsDroppedAndTrueRefused) {
  const std::string model =
      "<mujoco>\n<worldbody>\n<body>\n<freejoint align=\"ALIGN\"/>\n<geom "
      "size=\".1\"/>\n</body>\n</worldbody>\n</mujoco>\n";
  std::string off = model, on = model;
  off.replace(off.find("ALIGN"), 5, "false");
  on.replace(on.find("ALIGN"), 5, "true");
  EXPECT_EQ(loadModelFile(writeModelFile("model.xml", off)).model->njnt, 1);
  expectRefused(on, "4: <freejoint>", "align");
}

TEST(MjcfCompat, PositionDampratioIsRefused) {
  expectRefused(oneJointModel("<actuator>\n<position joint=\"j\" kp=\"10\" dampratio=\"1\"/></actuator>"),
                "3: <position>", "kv");
}

TEST(MjcfCompat, PositionInheritrangeIsRefused) {
  expectRefused(oneJointModel("<actuator>\n<position joint=\"j\" inheritrange=\"1\"/></actuator>"), "3: <position>",
                "ctrlrange");
}

TEST(MjcfCompat, BodyGravcompIsRefused) {
  expectRefused(oneJointModel("", "", "gravcomp=\"1\""), "4: <body>", "gravity_compensation");
}

TEST(MjcfCompat, JointActuatorfrcrangeIsRefused) {
  expectRefused(oneJointModel("", "actuatorfrcrange=\"-1 1\""), "5: <joint>", "forcerange");
}

TEST(MjcfCompat, JointActuatorgravcompIsRefused) {
  expectRefused(oneJointModel("", "actuatorgravcomp=\"true\""), "5: <joint>", "actuatorgravcomp");
}

TEST(MjcfCompat, FrameElementIsRefused) {
  expectRefused(
      "<mujoco>\n<worldbody>\n<frame pos=\"1 0 0\">\n<geom size=\".1\"/>\n</frame>\n</worldbody>\n</mujoco>\n",
      "3: <frame>", "children into the parent");
}

TEST(MjcfCompat, PluginsAreRefused) {
  expectRefused("<mujoco>\n<extension>\n<plugin plugin=\"mujoco.elasticity.cable\"/>\n</extension>\n</mujoco>\n",
                "2: <extension>", "plugins");
}

TEST(MjcfCompat, WeldBetweenSitesIsRefused) {
  expectRefused(oneJointModel("<equality>\n<weld site1=\"a\" site2=\"b\"/></equality>"), "3: <weld>", "relpose");
}

TEST(MjcfCompat, TheTableListsRewritesAndRefusals) {
  int rewritten = 0, refused = 0;
  for (const CompatRule& r : mjcfCompatRules()) (r.rewritten ? rewritten : refused)++;
  EXPECT_GE(rewritten, 6);
  EXPECT_GE(refused, 8);
}

}  // namespace
}  // namespace vmsim
