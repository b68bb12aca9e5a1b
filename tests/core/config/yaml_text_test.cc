// YAML text as vmsim reads it: a key given twice in any mapping is found with both marks
// (yaml-cpp keeps both and looks up the first), aliases are walked once, and a tab in the
// indentation is named in the syntax error.
#include "core/config/yaml_text.h"

#include <chrono>

#include <gtest/gtest.h>

#include "core/config/config_error.h"

namespace vmsim {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseYamlText(text, "f.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(YamlText, AKeyGivenTwiceIsFoundWithItsPathAndBothLines) {
  const YAML::Node n =
      YAML::Load("a: 1\ntasks:\n  - {type: posture, gain: 1}\n  - type: ee\n    gain: 2\n    gain: 3\n");
  const std::optional<DuplicateKey> d = findDuplicateKey(n);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->key, "tasks[1].gain");
  EXPECT_EQ(d->first.line, 4);
  EXPECT_EQ(d->second.line, 5);
  EXPECT_FALSE(findDuplicateKey(YAML::Load("a: {b: 1}\nc: {b: 2}\n")).has_value());  // one per mapping
  EXPECT_EQ(errorOf("sim:\n  duration: 1\ncontroller:\n  gain: 2\nsim:\n  duration: 5\n"),
            "f.yaml:5:1: key 'sim': given twice, at lines 1 and 5; a key may appear once in a mapping, and the second "
            "copy would be ignored: remove one");
  EXPECT_EQ(errorOf("a: [1, {b: 1, b: 2}]\n").substr(0, 72),
            "f.yaml:1:15: key 'a[1].b': given twice, at columns 9 and 15 of line 1; a");
}

// An alias names its anchor's node: walked once, so a billion-node alias bomb is cheap.
TEST(YamlText, AliasesAreWalkedOnce) {
  std::string bomb = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int k = 1; k < 10; ++k) {
    bomb += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 9; ++j) bomb += (j ? ", *a" : "*a") + std::to_string(k - 1);
    bomb += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf(bomb), "(no error)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_NE(errorOf("x: &m {k: 1, k: 2}\ny: *m\n").find("key 'x.k': given twice"), std::string::npos);
}

TEST(YamlText, ATabInTheIndentationIsNamed) {
  const std::string e = errorOf("model:\n  mjcf: arm.xml\nsim:\n\tduration: 1\n");
  EXPECT_NE(e.find("f.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_NE(e.find("line 4 indents with a tab; YAML indents with spaces only"), std::string::npos) << e;
  EXPECT_EQ(errorOf("a: [1,\n  2\n").find("tab"), std::string::npos);  // other syntax errors say nothing of tabs
}

}  // namespace
}  // namespace vmsim
