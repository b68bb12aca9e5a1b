// appendYamlEntry writes what yaml-cpp's Emitter writes (sequences in flow style) for every
// kind of node a config holds: the two texts are compared, entry by entry.
#include "core/config/yaml_emit.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

// yaml-cpp's text of the one-entry map {key: value}, sequences in flow style, plus "\n".
std::string yamlCppEntry(const std::string& key, const YAML::Node& value) {
  YAML::Emitter em;
  em.SetSeqFormat(YAML::Flow);
  em << YAML::BeginMap << YAML::Key << key << YAML::Value << value << YAML::EndMap;
  return std::string(em.c_str()) + "\n";
}

std::string entry(const std::string& key, const YAML::Node& value, int indent = 0) {
  std::string out;
  appendYamlEntry(&out, key, value, indent);
  return out;
}

TEST(YamlEmit, ScalarsAsYamlCppWritesThem) {
  // Plain ones and every kind yaml-cpp quotes (indicators, nulls, blanks, tabs, flow chars).
  const char* scalars[] = {"0.5",
                           "-1.5",
                           "1e-6",
                           "+3",
                           ".5",
                           "-x",
                           "ee",
                           "/a/b_c.xml",
                           "true",
                           "No",
                           "-",
                           "",
                           "null",
                           "Null",
                           "NULL",
                           "~",
                           "a b",
                           "x #y",
                           "a: b",
                           "a:b",
                           "a,b",
                           "[a]",
                           "{a}",
                           "a]",
                           "'q'",
                           "\"d\"",
                           "a\tb",
                           "*a",
                           "&a",
                           "!a",
                           "%a",
                           "@a",
                           "|a",
                           ">a",
                           "?x",
                           "line\nbreak",
                           "\xc3\xa9t\xc3\xa9"};
  for (const char* s : scalars) {
    const YAML::Node scalar(std::string{s});
    EXPECT_EQ(entry("k", scalar), yamlCppEntry("k", scalar)) << "[" << s << "]";
    EXPECT_EQ(entry(s, YAML::Node(1)), yamlCppEntry(s, YAML::Node(1))) << "key [" << s << "]";
    YAML::Node seq(YAML::NodeType::Sequence);
    seq.push_back(scalar);
    seq.push_back("b");
    EXPECT_EQ(entry("k", seq), yamlCppEntry("k", seq)) << "in a sequence: [" << s << "]";
  }
}

TEST(YamlEmit, SequencesAndMapsInEveryStyleTheyAreParsedWith) {
  const YAML::Node doc = YAML::Load(R"(
block_seq:
  - 1
  - 2
flow_seq: [0, 0.6, -1.2]
empty_seq: []
nested: [[1, 2], [], [3]]
null_value: ~
nulls: [~, 1]
flow_map: {a: 1, b: [x, y]}
empty_map: {}
block_map:
  kv: 80
  inner:
    deep: [1, {y: 2}]
  flow_inner: {z: 3}
tasks:
  - type: ee
    axes:
      - x
      - y
  - {type: posture, gain: 0.5}
quoted: {name: "needs: quotes", other: plain}
tagged: !!str 5
)");
  for (const auto& kv : doc) {
    const std::string key = kv.first.Scalar();
    EXPECT_EQ(entry(key, kv.second), yamlCppEntry(key, kv.second)) << key;
  }
}

TEST(YamlEmit, IndentsEveryLineOfAnEntry) {
  const YAML::Node doc = YAML::Load("m:\n  a: 1\n  b:\n    c: 'x: y'\n");
  EXPECT_EQ(entry("m", doc["m"], 4), "    m:\n      a: 1\n      b:\n        c: \"x: y\"\n");
}

}  // namespace
}  // namespace vmsim
