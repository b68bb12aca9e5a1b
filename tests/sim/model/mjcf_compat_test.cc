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
  EXPECT_EQ(lm.warnings.size(), 1u) << "one warning per rule";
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
  EXPECT_NE(e.find("model.xml:5: <joint name='j'>: MuJoCo 2.2.2 cannot load the MJCF model: Error: joint has `range` "
                   "but not `limited`"),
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

// A Menagerie-style model whose six servo classes set kv: one warning for the rewrite, naming
// every line it rewrote with its kp and kv (it named the first line only), and one for the
// ranges without limited, naming all of them.
TEST(MjcfCompat, OneWarningPerRewriteKindNamesEveryLine) {
  std::string text = "<mujoco model=\"six_servos\">\n  <default>\n";  // lines 1-2
  for (int i = 1; i <= 6; ++i) {                                      // lines 3-8
    text += "    <default class=\"servo" + std::to_string(i) + "\"><position kp=\"" + std::to_string(100 * i) +
            "\" kv=\"" + std::to_string(10 * i) + "\" ctrlrange=\"-1 1\"/></default>\n";
  }
  text +=
      "  </default>\n  <worldbody>\n    <body name=\"b\">\n      <joint name=\"j\" range=\"-2 2\"/>\n"
      "      <geom size=\".1\"/>\n    </body>\n  </worldbody>\n  <actuator>\n";  // lines 9-16
  for (int i = 1; i <= 6; ++i)                                                   // lines 17-22
    text += "    <position class=\"servo" + std::to_string(i) + "\" joint=\"j\"/>\n";
  text += "  </actuator>\n</mujoco>\n";
  const std::string path = writeModelFile("model.xml", text);
  const LoadedModel lm = loadModelFile(path);
  ASSERT_EQ(lm.warnings.size(), 2u);
  EXPECT_EQ(lm.warnings[0].rfind(path + ":3, 4, 5, 6, 7, 8, 17, 18, 19, 20, 21, 22: <position kv> (MuJoCo >= 2.3.3) "
                                        "rewritten to <general",
                                 0),
            0u)
      << lm.warnings[0];
  EXPECT_NE(lm.warnings[0].find("(line 3: kp = 100, kv = 10; line 4: kp = 200, kv = 20;"), std::string::npos)
      << lm.warnings[0];
  EXPECT_NE(lm.warnings[0].find("line 22: kp = 600, kv = 60)"), std::string::npos) << lm.warnings[0];
  EXPECT_EQ(lm.warnings[1].rfind(path + ":3, 4, 5, 6, 7, 8, 12: ranges without limited=\"true\"", 0), 0u)
      << lm.warnings[1];
  EXPECT_EQ(lm.model->actuator_biasprm[5 * mjNBIAS + 2], -60);
}

// kv="abc" became kv = 0 and kp="x y" kp = 1, with a warning claiming the same force.
TEST(MjcfCompat, AGainThatIsNotOneNumberIsRefusedAtItsLine) {
  const std::string own = refusal(oneJointModel("<actuator><position joint=\"j\" kp=\"50\" kv=\"abc\"/></actuator>"));
  EXPECT_NE(own.find("model.xml:2: <position>: attribute 'kv' = 'abc': not a gain vmsim can rewrite; allowed: one "
                     "finite number >= 0 (N s/m or N m s/rad;"),
            std::string::npos)
      << own;
  const std::string two = refusal(oneJointModel("<actuator><position joint=\"j\" kp=\"x y\" kv=\"5\"/></actuator>"));
  EXPECT_NE(two.find("model.xml:2: <position>: attribute 'kp' = 'x y': not a gain vmsim can rewrite; allowed: one "
                     "finite number >= 0 (N/m or N m/rad;"),
            std::string::npos)
      << two;
  EXPECT_NE(
      refusal(oneJointModel("<actuator><position joint=\"j\" kv=\"-5\"/></actuator>")).find("attribute 'kv' = '-5'"),
      std::string::npos);
  // In a class: the class's line, and the actuator that uses it.
  const std::string cls = refusal(oneJointModel(
      "<default>\n<default class=\"servo\"><position kp=\"1 2\"/></default>\n<default class=\"damped\"><position "
      "kv=\"3\"/></default>\n</default>\n<actuator>\n<position class=\"servo\" joint=\"j\" kv=\"4\"/></actuator>"));
  EXPECT_NE(cls.find("model.xml:3: <position>: attribute 'kp' = '1 2': not a gain vmsim can rewrite"),
            std::string::npos)
      << cls;
  EXPECT_NE(cls.find("; used by "), std::string::npos) << cls;
  EXPECT_NE(cls.find("model.xml:7: <position>"), std::string::npos) << cls;
}

TEST(MjcfCompat, TheTableListsRewritesAndRefusals) {
  int rewritten = 0, refused = 0;
  for (const CompatRule& r : mjcfCompatRules()) (r.rewritten ? rewritten : refused)++;
  EXPECT_GE(rewritten, 6);
  EXPECT_GE(refused, 8);
}

}  // namespace
}  // namespace vmsim
