// MuJoCo's load errors with the user's file and line where MuJoCo names none.
#include "sim/model/load_error.h"

#include <gtest/gtest.h>

namespace vmsim::load_error_test {
namespace {

std::vector<std::unique_ptr<XmlFile>> oneFile(const std::string& text) {
  std::vector<std::unique_ptr<XmlFile>> files;
  files.push_back(std::make_unique<XmlFile>(parseXmlText(text, "arm.urdf")));
  return files;
}

TEST(LoadError, ObjectNameIsLocatedWhereMujocoGivesNoLine) {
  const auto files = oneFile(
      "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"upper\"/>\n  <joint name=\"upper\" "
      "type=\"fixed\"/>\n</robot>\n");
  const ExplainedLoadError body = explainLoadError(
      "Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = upper, id = 2", files, {});
  EXPECT_EQ(body.where, "arm.urdf:3: <link name='upper'>");
  EXPECT_EQ(body.text,
            "Error: mass and inertia of moving bodies must be larger than mjMINVAL Object name = upper, id = 2");
  EXPECT_EQ(
      explainLoadError("Error: axis too small in joint 'upper' (id = 0)\nObject name = upper, id = 0", files, {}).where,
      "arm.urdf:4: <joint name='upper'>");
  // MuJoCo's own line: the element that starts on it.
  EXPECT_EQ(explainLoadError("XML Error: problem reading attribute 'xyz' Element 'link', line 2", files, {}).where,
            "arm.urdf:2: <link name='base'>");
  EXPECT_EQ(explainLoadError("XML Error: File 'b.xml' already included Element 'include', line 0", files, {}).where,
            "");
}

TEST(LoadError, ARepeatedNameListsEveryElementWithIt) {
  const auto files =
      oneFile("<mujoco>\n<keyframe>\n<key name=\"home\"/>\n<key name=\"home\"/>\n</keyframe>\n</mujoco>\n");
  const ExplainedLoadError e =
      explainLoadError("Error: repeated name in key array, position 1\nObject name = home, id = 1", files, {});
  EXPECT_EQ(e.where, "arm.urdf:4: <key name='home'>");
  EXPECT_EQ(e.text,
            "Error: repeated name in key array, position 1 Object name = home, id = 1 (arm.urdf:3: <key name='home'>, "
            "arm.urdf:4: <key name='home'>; names must be unique among the <key>s)");
}

TEST(LoadError, InMemoryMeshNamesBecomeTheirPaths) {
  MeshFile m;
  m.vfs_name = "vmsim_mesh_2_base.stl";
  m.path = "ur/meshes/collision/base.stl";
  EXPECT_EQ(explainLoadError("Error: could not open STL file 'vmsim_mesh_2_base.stl'\nObject name = vmsim_mesh_2_base, "
                             "id = 0",
                             oneFile("<robot/>"), {m})
                .text,
            "Error: could not open STL file 'ur/meshes/collision/base.stl' Object name = ur/meshes/collision/base.stl, "
            "id = 0");
}

TEST(LoadError, KeyframeSizeErrorIsParsed) {
  const KeyframeSizeError k = parseKeyframeSizeError("Error: key 1: invalid ctrl size, expected length 5");
  EXPECT_EQ(k.key, 1);
  EXPECT_EQ(k.field, "ctrl");
  EXPECT_EQ(parseKeyframeSizeError("Error: mass and inertia").key, -1);
}

}  // namespace
}  // namespace vmsim::load_error_test
