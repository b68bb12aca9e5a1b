// Loading model files as users bring them: bad files are ConfigErrors (exit 2) that name the
// file and the line (vmsim's own check, or MuJoCo's line/element), never raw MuJoCo text.
#include "sim/model/model_file.h"

#include <gtest/gtest.h>

#include "core/config/config_schema.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim {
namespace {

using testing::kMenagerieStyleArm;
using testing::writeModelFile;

// The message of the ConfigError that loading `path` throws ("" if it loads).
std::string loadError(const std::string& path) {
  try {
    loadModelFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, MenagerieStyleArmLoadsUnmodifiedWithOneWarningPerRewrite) {
  const std::string path = writeModelFile("arm.xml", kMenagerieStyleArm);
  const LoadedModel lm = loadModelFile(path);
  EXPECT_EQ(lm.format, ModelFormat::Mjcf);
  EXPECT_EQ(lm.model->opt.integrator, mjINT_IMPLICIT);
  EXPECT_EQ(lm.model->nkey, 2);
  ASSERT_EQ(lm.warnings.size(), 1u);
  EXPECT_NE(lm.warnings[0].find(path + ":3: <option>"), std::string::npos) << lm.warnings[0];
  EXPECT_NE(lm.warnings[0].find("implicitfast"), std::string::npos);
}

TEST(ModelFile, UnparsableXmlNamesFileAndLine) {
  const std::string path = writeModelFile("bad.xml", "<mujoco>\n<worldbody>\n<body>\n</worldbody>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("not well-formed XML"), std::string::npos) << e;
}

TEST(ModelFile, EmptyFileAndDevNullAreRefusedWithTheFile) {
  const std::string path = writeModelFile("empty.xml", "");
  EXPECT_NE(loadError(path).find(path + ": "), std::string::npos) << loadError(path);
  EXPECT_NE(loadError("/dev/null").find("/dev/null"), std::string::npos) << loadError("/dev/null");
}

TEST(ModelFile, NotARobotModelNamesTheRootElement) {
  const std::string path = writeModelFile("page.xml", "<html><body/></html>\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":1: <html>"), std::string::npos) << e;
  EXPECT_NE(e.find("MJCF (<mujoco>) and URDF (<robot>)"), std::string::npos) << e;
}

TEST(ModelFile, MissingIncludeNamesTheIncludeLine) {
  const std::string path = writeModelFile("main.xml", "<mujoco>\n  <include file=\"parts.xml\"/>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":2: <include>"), std::string::npos) << e;
  EXPECT_NE(e.find("parts.xml' does not exist"), std::string::npos) << e;
}

TEST(ModelFile, IncludeOfItselfIsRefused) {
  const std::string path = writeModelFile("self.xml", "<mujoco>\n\n  <include file=\"self.xml\"/>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":3: <include>"), std::string::npos) << e;
  EXPECT_NE(e.find("includes itself"), std::string::npos) << e;
}

TEST(ModelFile, ZeroMassBodyGivesMujocosLine) {
  const std::string path = writeModelFile("massless.xml",
                                          "<mujoco>\n<worldbody>\n<body name=\"b\">\n<joint/>\n<geom size=\".1\" "
                                          "mass=\"0\"/>\n</body>\n</worldbody>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_EQ(e.rfind(path + ":3: <body name='b'>: MuJoCo 2.2.2 cannot load the MJCF model: ", 0), 0u) << e;
  EXPECT_NE(e.find("mass and inertia of moving bodies"), std::string::npos) << e;
  EXPECT_NE(e.find("line = 3"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(ModelFile, MissingMeshGivesMujocosLine) {
  const std::string path = writeModelFile("mesh.xml",
                                          "<mujoco>\n<asset>\n<mesh name=\"m\" file=\"hand.stl\"/>\n</asset>\n"
                                          "<worldbody><geom type=\"mesh\" mesh=\"m\"/></worldbody>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":3: <mesh name='m'>: MuJoCo 2.2.2 cannot load"), std::string::npos) << e;
  EXPECT_NE(e.find("hand.stl"), std::string::npos) << e;
  EXPECT_NE(e.find("line = 3"), std::string::npos) << e;
}

TEST(ModelFile, WrongKeyframeSizeNamesTheKeyLine) {
  const std::string path = writeModelFile(
      "key.xml",
      "<mujoco>\n<worldbody>\n<body>\n<joint/>\n<geom size=\".1\"/>\n</body>\n</worldbody>\n"
      "<keyframe>\n<key name=\"a\" qpos=\"0\"/>\n<key name=\"b\" qpos=\"1 2\"/>\n</keyframe>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_EQ(e, path +
                   ":10: <key name='b'>: attribute 'qpos' = '1 2': 2 values; allowed: 1 (one per joint coordinate, "
                   "in model order: joint0); 1 too many");
}

// MuJoCo said "key 0: invalid qpos size, expected length 6": not how many were given, nor
// which joints the keyframe lacks.
TEST(ModelFile, ShortKeyframeSaysHowManyValuesItGivesAndWhichJointsLackOne) {
  std::string arm = testing::kMenagerieStyleArm;
  arm.replace(arm.find("qpos=\"0.3 0.9 -1.2 0 0.02 0.02\""), 31, "qpos=\"0.3 0.9 -1.2 0\"");
  const std::string path = writeModelFile("arm.xml", arm);
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path + ":58: <key name='home'>: attribute 'qpos' = '0.3 0.9 -1.2 0': 4 values; allowed: 6 (one per "
                          "joint coordinate, in model order: j1, j2, j3, j4, finger_left, finger_right); missing: "
                          "finger_left, finger_right"),
            std::string::npos)
      << e;
  std::string ctrl = testing::kMenagerieStyleArm;
  ctrl.replace(ctrl.find("ctrl=\"-0.5 0.5 -0.4 0.2 255\""), 28, "ctrl=\"-0.5 0.5 -0.4 0.2 255 1 2\"");
  const std::string e2 = loadError(writeModelFile("ctrl.xml", ctrl));
  EXPECT_NE(e2.find(":59: <key name='reach'>: attribute 'ctrl' = '-0.5 0.5 -0.4 0.2 255 1 2': 7 values; allowed: 5 "
                    "(one per actuator, in model order: a1, a2, a3, a4, gripper); 2 too many"),
            std::string::npos)
      << e2;
}

// "repeated name in key array ... Object name = home" named no line.
TEST(ModelFile, DuplicateKeyframeNameNamesBothKeys) {
  std::string arm = testing::kMenagerieStyleArm;
  arm.replace(arm.find("<key name=\"reach\""), 17, "<key name=\"home\"");
  const std::string path = writeModelFile("arm.xml", arm);
  const std::string e = loadError(path);
  EXPECT_NE(e.find("repeated name in key array"), std::string::npos) << e;
  EXPECT_NE(e.find(path + ":58: <key name='home'>, " + path + ":59: <key name='home'>; names must be unique"),
            std::string::npos)
      << e;
}

// MuJoCo 2.2.2 reads nan (a warning) and inf (nothing) and compiles a model whose first step
// is not finite: a NaN mass, an inf position.
TEST(ModelFile, NanOrInfNumberIsRefusedAtItsAttribute) {
  for (const char* bad : {"mass=\"nan\"", "pos=\"0 0 inf\"", "mass=\"-nan\""}) {
    std::string arm = testing::kMenagerieStyleArm;
    arm.replace(arm.find("<geom fromto=\"0 0 0 0 0 0.2\"/>"), 30,
                std::string("<geom fromto=\"0 0 0 0 0 0.2\" ") + bad + "/>");
    const std::string path = writeModelFile("arm.xml", arm);
    const std::string e = loadError(path);
    EXPECT_EQ(e.rfind(path + ":21: <geom>: attribute '", 0), 0u) << e;
    EXPECT_NE(e.find("not finite; allowed: finite numbers"), std::string::npos) << e;
  }
}

// The readers print nothing: their warnings are returned, for the command to report once.
TEST(ModelFile, RewriteWarningsAreReturnedNotPrinted) {
  const std::string path = writeModelFile("arm.xml", kMenagerieStyleArm);
  ::testing::internal::CaptureStderr();
  const LoadedModel lm = loadModelFile(path);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_EQ(lm.warnings.size(), 1u);
}

// A rewrite keeps every element on its line, so MuJoCo's line numbers still point into the
// user's file: the zero-mass body is on line 5 of the original, after an <option> rewritten.
TEST(ModelFile, RewrittenModelKeepsMujocosLineNumbers) {
  const std::string path = writeModelFile(
      "lines.xml",
      "<mujoco>\n<option integrator=\"implicitfast\"/>\n<!-- a comment\n over lines -->\n"
      "<worldbody><body name=\"b\">\n<joint/>\n<geom size=\".1\" mass=\"0\"/>\n</body>\n</worldbody>\n</mujoco>\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find("line = 5"), std::string::npos) << e;
}

TEST(ModelFile, IncludedFilesAreCheckedAndRewrittenToo) {
  writeModelFile("options.xml", "<mujoco>\n\n<option integrator=\"implicitfast\"/>\n</mujoco>\n");
  const std::string path =
      writeModelFile("main.xml",
                     "<mujoco>\n<include file=\"options.xml\"/>\n"
                     "<worldbody><body><joint/><geom size=\".1\"/></body></worldbody>\n</mujoco>\n");
  const LoadedModel lm = loadModelFile(path);
  EXPECT_EQ(lm.model->opt.integrator, mjINT_IMPLICIT);
  ASSERT_EQ(lm.warnings.size(), 1u);
  EXPECT_NE(lm.warnings[0].find("options.xml:3: <option>"), std::string::npos) << lm.warnings[0];
}

TEST(ModelFile, UrdfKeepsFixedToolLinkAsABody) {
  const std::string path = writeModelFile("arm.urdf", R"(<robot name="two_link">
  <link name="base"/>
  <link name="upper"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool0"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="flange" type="fixed"><parent link="upper"/><child link="tool0"/><origin xyz="0.4 0 0"/></joint>
</robot>
)");
  const LoadedModel lm = loadModelFile(path);
  EXPECT_EQ(lm.format, ModelFormat::Urdf);
  const int tool = mj_name2id(lm.model.get(), mjOBJ_BODY, "tool0");
  ASSERT_GT(tool, 0);
  EXPECT_NEAR(lm.model->body_pos[3 * tool], 0.4, 1e-12);
  const int j = mj_name2id(lm.model.get(), mjOBJ_JOINT, "shoulder");
  EXPECT_EQ(lm.model->jnt_limited[j], 1);
  EXPECT_NEAR(lm.model->jnt_range[2 * j + 1], 2.0, 1e-12);
}

}  // namespace
}  // namespace vmsim
