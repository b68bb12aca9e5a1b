// vmsim's checks of a URDF before MuJoCo's URDF reader sees it, on a ROS-style URDF with one
// thing wrong at a time: each is exit 2 at the line of the element, with the attribute, its
// value and what is allowed. Before these checks an unknown joint type crashed MuJoCo's
// reader (SIGSEGV), an inverted limit made the joint unlimited, an origin of inf or 1e308
// loaded and the run failed, and most errors named no line.
#include "sim/model/urdf_check.h"

#include <gtest/gtest.h>

#include "core/config/config_schema.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim::urdf_check_test {
namespace {

using testing::kRosStyleUrdf;
using testing::writeModelFile;

// kRosStyleUrdf with the first `from` after `after` replaced by `to`.
std::string urdfWith(const std::string& after, const std::string& from, const std::string& to) {
  std::string s = kRosStyleUrdf;
  const size_t at = s.find(from, s.find(after));
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The ConfigError of loading `text` as arm.urdf, with the path cut to "arm.urdf" ("" if it loads).
std::string loadError(const std::string& text) {
  const std::string path = writeModelFile("arm.urdf", text);
  try {
    loadModelFile(path);
  } catch (const ConfigError& e) {
    std::string m = e.what();
    for (size_t at = m.find(path); at != std::string::npos; at = m.find(path)) m.replace(at, path.size(), "arm.urdf");
    return m;
  }
  return "";
}

TEST(UrdfCheck, RosStyleArmLoads) {
  const LoadedModel lm = loadModelFile(writeModelFile("arm.urdf", kRosStyleUrdf));
  EXPECT_EQ(lm.model->njnt, 3);
  EXPECT_EQ(lm.model->jnt_limited[0], 1);
}

TEST(UrdfCheck, UnknownJointTypeIsRefusedAtItsLine) {
  for (const char* type : {"Revolute", "", "fixed ", "revolving"}) {
    SCOPED_TRACE(type);
    const std::string e =
        loadError(urdfWith("shoulder_pan_joint", "type=\"revolute\"", std::string("type=\"") + type + "\""));
    EXPECT_EQ(e, std::string("arm.urdf:26: <joint name='shoulder_pan_joint'>: attribute 'type' = '") + type +
                     "': not a URDF joint type; allowed: revolute, continuous, prismatic, fixed, planar, floating "
                     "(from the link 'world' only); lower case, no spaces");
  }
  EXPECT_NE(
      loadError(urdfWith("shoulder_pan_joint", " type=\"revolute\"", "")).find("attribute 'type' (not given): missing"),
      std::string::npos);
}

TEST(UrdfCheck, OriginOfInfOr1e308IsRefused) {
  for (const char* xyz : {"inf 0 0", "1e308 0 0", "0 0 nan", "1e7 0 0"}) {
    SCOPED_TRACE(xyz);
    const std::string e =
        loadError(urdfWith("tool0_fixed_joint", "xyz=\"0.3 0 0\"", std::string("xyz=\"") + xyz + "\""));
    EXPECT_EQ(e, std::string("arm.urdf:51: <origin>: attribute 'xyz' = '") + xyz +
                     "': out of range; allowed: 3 finite numbers, |x| <= 1e6 m");
  }
  EXPECT_NE(
      loadError(urdfWith("elbow_joint", "rpy=\"0 0 0\"", "rpy=\"0 0\""))
          .find("arm.urdf:44: <origin>: attribute 'rpy' = '0 0': 2 numbers; allowed: 3 finite numbers, |x| <= 1e6 rad"),
      std::string::npos);
  EXPECT_NE(loadError(urdfWith("upper_arm_link", "xyz=\"0.2 0 0\"", "xyz=\"0.2 abc 0\""))
                .find("arm.urdf:15: <origin>: attribute 'xyz' = '0.2 abc 0': not a list of numbers"),
            std::string::npos);
}

TEST(UrdfCheck, DuplicateOrEmptyNamesAreRefused) {
  EXPECT_EQ(loadError(urdfWith("<link name=\"upper_arm_link\"", "upper_arm_link", "shoulder_link")),
            "arm.urdf:14: <link name='shoulder_link'>: attribute 'name' = 'shoulder_link': the name of another link "
            "(line 9); allowed: a name unique among the links");
  EXPECT_EQ(loadError(urdfWith("<joint name=\"elbow_joint\"", "elbow_joint", "shoulder_lift_joint")),
            "arm.urdf:41: <joint name='shoulder_lift_joint'>: attribute 'name' = 'shoulder_lift_joint': the name of "
            "another joint (line 34); allowed: a name unique among the joints");
  EXPECT_EQ(loadError(urdfWith("<joint name=\"elbow_joint\"", "elbow_joint", "")),
            "arm.urdf:41: <joint name=''>: attribute 'name' = '': no name; allowed: a name, unique among the joints");
}

TEST(UrdfCheck, MassesMustBePositiveOnMovingLinks) {
  for (const char* mass : {"-1", "nan", "inf", "1e9"}) {
    SCOPED_TRACE(mass);
    const std::string e = loadError(urdfWith("forearm_link", "value=\"1.5\"", std::string("value=\"") + mass + "\""));
    EXPECT_EQ(e.rfind(std::string("arm.urdf:20: <mass>: attribute 'value' = '") + mass + "': ", 0), 0u) << e;
    EXPECT_NE(e.find("|x| <= 1e6 kg"), std::string::npos) << e;
  }
  EXPECT_EQ(loadError(urdfWith("forearm_link", "value=\"1.5\"", "value=\"0\"")),
            "arm.urdf:20: <mass>: attribute 'value' = '0': link 'forearm_link' is moved by joint 'elbow_joint' (line "
            "41) but has no mass, nor have the links fixed to it; allowed: a mass > 0 kg (<inertial><mass "
            "value=\"...\"/>) on a link moved by a joint");
  EXPECT_NE(loadError(urdfWith("forearm_link", "ixx=\"0.002\"", "ixx=\"-0.002\""))
                .find("arm.urdf:21: <inertia>: attribute 'ixx' = '-0.002': out of range; allowed: a number >= 0"),
            std::string::npos);
  // A mass on a link fixed to the moving one counts (MuJoCo welds them into one body).
  const std::string tool_mass = urdfWith("forearm_link", "value=\"1.5\"", "value=\"0\"");
  std::string welded = tool_mass;
  welded.replace(welded.find("<link name=\"tool0\"/>"), 20,
                 "<link name=\"tool0\"><inertial><mass value=\"1\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" "
                 "iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>");
  EXPECT_EQ(loadError(welded), "");
}

TEST(UrdfCheck, ZeroAxisIsRefused) {
  EXPECT_EQ(loadError(urdfWith("elbow_joint", "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>")),
            "arm.urdf:45: <axis>: attribute 'xyz' = '0 0 0': a zero axis; allowed: a direction of norm >= 1e-9 (MuJoCo "
            "normalises it)");
}

TEST(UrdfCheck, FloatingJointOnlyFromTheWorldLink) {
  const std::string e = loadError(urdfWith("shoulder_pan_joint", "type=\"revolute\"", "type=\"floating\""));
  EXPECT_EQ(e.rfind("arm.urdf:26: <joint name='shoulder_pan_joint'>: attribute 'type' = 'floating': a floating joint "
                    "from the link 'base_link'; allowed: floating joints from the link 'world' only",
                    0),
            0u)
      << e;
  // From the link "world" (MuJoCo's world body) it is the free joint of a floating base.
  std::string world = kRosStyleUrdf;
  world.replace(world.find("  <link name=\"base_link\">"), 0,
                "  <link name=\"world\"/>\n  <joint name=\"float\" type=\"floating\"><parent link=\"world\"/><child "
                "link=\"base_link\"/></joint>\n");
  const LoadedModel lm = loadModelFile(writeModelFile("world.urdf", world));
  EXPECT_EQ(lm.model->jnt_type[0], mjJNT_FREE);
}

TEST(UrdfCheck, MissingLinksAreNamedWithTheNearest) {
  EXPECT_EQ(loadError(urdfWith("elbow_joint", "<parent link=\"upper_arm_link\"/>", "<parent link=\"upper_arm_lnk\"/>")),
            "arm.urdf:42: <parent>: attribute 'link' = 'upper_arm_lnk': no such link (did you mean 'upper_arm_link'?); "
            "allowed: the name of a <link> of the file");
  EXPECT_EQ(loadError(urdfWith("elbow_joint", "    <child link=\"forearm_link\"/>\n", "")),
            "arm.urdf:41: <joint name='elbow_joint'>: no <child link=\"...\"/>; a joint names its parent and its child "
            "link");
}

TEST(UrdfCheck, InvertedOrMissingLimitIsRefused) {
  EXPECT_EQ(loadError(urdfWith("elbow_joint", "lower=\"-3.14\" upper=\"3.14\"", "lower=\"3.14\" upper=\"-3.14\"")),
            "arm.urdf:46: <limit>: attribute 'lower' = '3.14': above upper = '-3.14'; allowed: <limit lower=\"..\" "
            "upper=\"..\"/> with lower <= upper (rad, |x| <= 1e6 rad); a joint without limits is type continuous");
  EXPECT_NE(loadError(urdfWith("elbow_joint",
                               "    <limit lower=\"-3.14\" upper=\"3.14\" effort=\"100\" velocity=\"3.15\"/>\n", ""))
                .find("arm.urdf:41: <joint name='elbow_joint'>: attribute 'type' = 'revolute': a revolute joint "
                      "without <limit>"),
            std::string::npos);
  EXPECT_NE(
      loadError(urdfWith("elbow_joint", "lower=\"-3.14\" ", ""))
          .find(
              "arm.urdf:46: <limit>: attribute 'lower' (not given): missing (ROS reads 0, MuJoCo an unlimited joint)"),
      std::string::npos);
  EXPECT_NE(loadError(urdfWith("elbow_joint", "effort=\"100\"", "effort=\"-1\""))
                .find("attribute 'effort' = '-1': out of range"),
            std::string::npos);
  // A continuous joint needs none.
  std::string continuous =
      urdfWith("elbow_joint", "    <limit lower=\"-3.14\" upper=\"3.14\" effort=\"100\" velocity=\"3.15\"/>\n", "");
  continuous.replace(continuous.find("type=\"revolute\"", continuous.find("elbow_joint")), 15, "type=\"continuous\"");
  EXPECT_EQ(loadError(continuous), "");
}

TEST(UrdfCheck, ATreeWithOneRoot) {
  EXPECT_EQ(loadError(urdfWith("tool0_fixed_joint", "<child link=\"tool0\"/>", "<child link=\"upper_arm_link\"/>")),
            "arm.urdf:50: <child>: attribute 'link' = 'upper_arm_link': already the child of joint "
            "'shoulder_lift_joint' (line 34); allowed: a link that is the child of one joint only (a URDF is a tree)");
  EXPECT_EQ(
      loadError(urdfWith("<link name=\"tool0\"/>", "<link name=\"tool0\"/>",
                         "<link name=\"tool0\"/><link name=\"camera\"/>")),
      "arm.urdf:24: <link name='camera'>: attribute 'name' = 'camera': a second root link (no joint has it as its "
      "child; the first root is 'base_link'); allowed: one root link: every other link is the child of a joint (a "
      "URDF is one tree)");
  EXPECT_EQ(
      loadError(urdfWith("shoulder_pan_joint", "<parent link=\"base_link\"/>", "<parent link=\"forearm_link\"/>")),
      "arm.urdf:9: <link name='shoulder_link'>: attribute 'name' = 'shoulder_link': not below the root link "
      "'base_link' (on a loop of joints); allowed: a tree: every link hangs from the root link");
  EXPECT_EQ(loadError(urdfWith("elbow_joint", "<parent link=\"upper_arm_link\"/>", "<parent link=\"forearm_link\"/>")),
            "arm.urdf:43: <child>: attribute 'link' = 'forearm_link': the joint's parent link; allowed: another link");
}

TEST(UrdfCheck, ChainOf10000LinksIsRefusedAtOnce) {
  std::string text = "<robot name=\"long\">\n";
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
      "izz=\"0.01\"/></inertial>";
  for (int i = 0; i <= 10000; ++i) text += "<link name=\"l" + std::to_string(i) + "\">" + inertial + "</link>\n";
  for (int i = 1; i <= 10000; ++i) {
    text += "<joint name=\"j" + std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) +
            "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/></joint>\n";
  }
  text += "</robot>\n";
  EXPECT_EQ(loadError(text),
            "arm.urdf:1002: <link name='l1000'>: attribute 'name' = 'l1000': link 1001 of 10001; "
            "allowed: at most 1000 links");
  // 300 links, one chain: deeper than 200 joints.
  std::string deep = text.substr(0, text.find("<link name=\"l301\""));
  for (int i = 1; i <= 300; ++i) {
    deep += "<joint name=\"j" + std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) +
            "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/></joint>\n";
  }
  deep += "</robot>\n";
  EXPECT_NE(loadError(deep).find("<joint name='j201'>: attribute 'name' = 'j201': joint 201 below the root link; "
                                 "allowed: at most 200 joints from the root to any link"),
            std::string::npos);
}

TEST(UrdfCheck, GeometrySizesArePositive) {
  EXPECT_EQ(loadError(urdfWith("shoulder_link", "<box size=\"0.1 0.1 0.2\"/>", "<box size=\"0.1 0 0.2\"/>")),
            "arm.urdf:12: <box>: attribute 'size' = '0.1 0 0.2': a size <= 0; allowed: 3 numbers > 0 m, |x| <= 1e6 m");
  EXPECT_NE(loadError(urdfWith("base_link", "radius=\"0.08\"", "radius=\"-0.08\""))
                .find("arm.urdf:6: <cylinder>: attribute 'radius' = '-0.08': out of range; allowed: a number > 0"),
            std::string::npos);
}

// What MuJoCo still refuses after vmsim's checks names the link's line.
TEST(UrdfCheck, MujocosRemainingErrorsNameTheLink) {
  const std::string e = loadError(urdfWith("upper_arm_link", "ixx=\"0.004\"", "ixx=\"0.5\""));
  EXPECT_NE(e.find("inertia must satisfy A + B >= C"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("arm.urdf:14: <link name='upper_arm_link'>: MuJoCo 2.2.2 cannot load the URDF model: ", 0), 0u)
      << e;
}

}  // namespace
}  // namespace vmsim::urdf_check_test
