// Includes as MuJoCo reads them: each file at most once. A file included a second time is
// refused at once, naming both <include> lines: a fan-out of includes (each file including
// the next ten times) used to be walked to the end (10^6 visits for the third file: 48 s, then
// std::bad_alloc), and a file included twice inside an include was MuJoCo's "line 0".
#include "sim/model/include_tree.h"

#include <chrono>
#include <fstream>

#include <gtest/gtest.h>

#include "core/config/config_schema.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim::include_tree_test {
namespace {

using testing::writeModelFile;

std::string loadError(const std::string& path) {
  try {
    loadModelFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(IncludeTree, FanOutIsRefusedAtTheSecondIncludeOfAFile) {
  // part1.xml .. part9.xml: each includes the next ten times, on lines 2 .. 11.
  std::string dir;
  for (int i = 1; i <= 9; ++i) {
    std::string text = "<mujoco>\n";
    for (int k = 0; k < 10 && i < 9; ++k) text += "  <include file=\"part" + std::to_string(i + 1) + ".xml\"/>\n";
    text += i == 9 ? "  <option timestep=\"0.002\"/>\n</mujoco>\n" : "</mujoco>\n";
    const std::string p = writeModelFile("part" + std::to_string(i) + ".xml", text);
    dir = p.substr(0, p.rfind('/') + 1);
  }
  const std::string main =
      writeModelFile("arm.xml",
                     "<mujoco model=\"fan\">\n  <include file=\"part1.xml\"/>\n  <worldbody>\n    <body name=\"b\">\n"
                     "      <joint name=\"j\"/>\n      <geom size=\".1\"/>\n    </body>\n  </worldbody>\n</mujoco>\n");
  const auto start = std::chrono::steady_clock::now();
  const std::string e = loadError(main);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(e, dir + "part8.xml:3: <include>: 'part9.xml' is already included at " + dir +
                   "part8.xml:2; MuJoCo includes a file at most once: remove one of the two <include>s");
}

TEST(IncludeTree, FileIncludedTwiceInsideAnIncludeNamesBothLines) {
  writeModelFile("options.xml", "<mujoco>\n  <option timestep=\"0.002\"/>\n</mujoco>\n");
  writeModelFile("assets.xml",
                 "<mujoco>\n  <include file=\"options.xml\"/>\n  <asset/>\n  <include file=\"options.xml\"/>\n"
                 "</mujoco>\n");
  const std::string main =
      writeModelFile("arm.xml",
                     "<mujoco>\n  <include file=\"assets.xml\"/>\n  <worldbody>\n    <body>\n      <joint/>\n"
                     "      <geom size=\".1\"/>\n    </body>\n  </worldbody>\n</mujoco>\n");
  const std::string dir = main.substr(0, main.rfind('/') + 1);
  const std::string e = loadError(main);
  EXPECT_NE(e.find(dir + "assets.xml:4: <include>: 'options.xml' is already included at " + dir + "assets.xml:2"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("line 0"), std::string::npos) << e;
}

// Two files that include the same third one (a diamond): MuJoCo refuses it as well.
TEST(IncludeTree, SharedIncludeOfTwoFilesIsRefused) {
  writeModelFile("common.xml", "<mujoco>\n  <option timestep=\"0.002\"/>\n</mujoco>\n");
  writeModelFile("left.xml", "<mujoco>\n  <include file=\"common.xml\"/>\n</mujoco>\n");
  writeModelFile("right.xml", "<mujoco>\n\n  <include file=\"common.xml\"/>\n</mujoco>\n");
  const std::string main = writeModelFile(
      "arm.xml", "<mujoco>\n  <include file=\"left.xml\"/>\n  <include file=\"right.xml\"/>\n</mujoco>\n");
  const std::string e = loadError(main);
  EXPECT_NE(e.find("right.xml:3: <include>: 'common.xml' is already included at "), std::string::npos) << e;
  EXPECT_NE(e.find("left.xml:2"), std::string::npos) << e;
}

TEST(IncludeTree, EveryFileOnceInIncludeOrder) {
  writeModelFile("b.xml", "<mujoco>\n  <include file=\"c.xml\"/>\n</mujoco>\n");
  writeModelFile("c.xml", "<mujoco/>\n");
  writeModelFile("d.xml", "<mujoco/>\n");
  const std::string main =
      writeModelFile("a.xml", "<mujoco>\n  <include file=\"b.xml\"/>\n  <include file=\"d.xml\"/>\n</mujoco>\n");
  const IncludeTree tree(main);
  ASSERT_EQ(tree.files.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const std::string name = tree.files[i]->path.substr(tree.files[i]->path.rfind('/') + 1);
    EXPECT_EQ(name, std::string(1, static_cast<char>('a' + i)) + ".xml");
  }
}

}  // namespace
}  // namespace vmsim::include_tree_test
