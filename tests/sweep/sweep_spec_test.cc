#include "sweep/sweep_spec.h"

#include <set>

#include <gtest/gtest.h>

#include "sweep/sweep.h"
#include "tests/sweep/sweep_test_support.h"

namespace vmsim {
namespace {

using testing::readText;
using testing::repoPath;
using testing::TempDir;
using testing::writeSweep;
using testing::writeText;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

TEST(SweepSpec, GridIsACartesianProductWithTheLastKeyFastest) {
  TempDir dir;
  const SweepSpec s = loadSweepFile(writeSweep(dir, "g.yaml",
                                               "grid:\n"
                                               "  controller.gain: [1, 10]\n"
                                               "  controller.method: [inverse, pinv, dls]\n"));
  ASSERT_EQ(s.runs.size(), 6u);
  EXPECT_EQ(s.name, "g");
  EXPECT_EQ(s.rank_by, "rms_position_error_m");
  EXPECT_EQ(s.varied_keys, (std::vector<std::string>{"controller.gain", "controller.method"}));
  const std::vector<std::string> labels = {"gain=1, method=inverse",  "gain=1, method=pinv",  "gain=1, method=dls",
                                           "gain=10, method=inverse", "gain=10, method=pinv", "gain=10, method=dls"};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(s.runs[i].index, i);
    EXPECT_EQ(s.runs[i].label, labels[i]);
    ASSERT_EQ(s.runs[i].overrides.size(), 2u);
    EXPECT_EQ(s.runs[i].overrides[0].assignment(), "controller.gain=" + std::string(i < 3 ? "1" : "10"));
  }
  EXPECT_EQ(s.runs[4].overrides[1].assignment(), "controller.method=pinv");
}

TEST(SweepSpec, RunsAreCrossedWithTheGridRunsOuter) {
  TempDir dir;
  const SweepSpec s = loadSweepFile(writeSweep(dir, "r.yaml",
                                               "set: {sim.duration: 2}\n"
                                               "runs:\n"
                                               "  - {label: slow, set: {target: {period: 10}}}\n"
                                               "  - {set: {target.period: 2}}\n"
                                               "grid: {controller: {feedforward: [true, false]}}\n"));
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(s.runs[0].label, "slow, feedforward=true");
  EXPECT_EQ(s.runs[1].label, "slow, feedforward=false");
  EXPECT_EQ(s.runs[2].label, "period=2, feedforward=true");
  // Common first, then the run's set, then the grid (later wins).
  ASSERT_EQ(s.runs[3].overrides.size(), 3u);
  EXPECT_EQ(s.runs[3].overrides[0].assignment(), "sim.duration=2");
  EXPECT_EQ(s.runs[3].overrides[1].assignment(), "target.period=2");
  EXPECT_EQ(s.runs[3].overrides[2].assignment(), "controller.feedforward=false");
  EXPECT_EQ(s.varied_keys, (std::vector<std::string>{"target.period", "controller.feedforward"}));
  EXPECT_EQ(s.common.size(), 1u);
}

TEST(SweepSpec, NoGridAndNoRunsIsOneBaseRun) {
  TempDir dir;
  const SweepSpec s = loadSweepFile(writeSweep(dir, "one.yaml", "name: single\n"));
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs[0].label, "base");
  EXPECT_EQ(s.name, "single");
}

// The name becomes out/sweeps/<name>: anything that is not one plain file-name component (a
// path up, an absolute path, a subdirectory, a hidden name) is refused at its line.
TEST(SweepSpec, ANameThatIsAPathIsRefusedAtItsLine) {
  TempDir dir;
  for (const char* bad : {"../../../../victim", "/tmp/victim", "a/b", "..", ".", ".hidden", "-x", "tab\tname"}) {
    SCOPED_TRACE(bad);
    const std::string e =
        errorOf([&] { loadSweepFile(writeSweep(dir, "n.yaml", "name: \"" + std::string(bad) + "\"\n")); });
    EXPECT_NE(e.find("n.yaml:2:7: key 'name': '"), std::string::npos) << e;
    EXPECT_NE(e.find("is not a plain name; a name is 1 to 100 letters, digits and _ - . +"), std::string::npos) << e;
  }
  EXPECT_NE(errorOf([&] {
              loadSweepFile(writeSweep(dir, "n.yaml", "name: " + std::string(101, 'a') + "\n"));
            }).find("is not a plain name"),
            std::string::npos);
  // The default name (the file's stem) is checked too: "...yaml" has the stem "..".
  EXPECT_NE(errorOf([&] { loadSweepFile(writeSweep(dir, "...yaml", "")); }).find("give a 'name:'"), std::string::npos);
  for (const std::string& good :
       {std::string("gain_sweep"), std::string("uvms-weights.v2"), std::string("k+ff"), std::string(100, 'a')}) {
    EXPECT_EQ(loadSweepFile(writeSweep(dir, "n.yaml", "name: " + good + "\n")).name, good);
  }
  EXPECT_TRUE(isPlainSweepName("Tracking2"));
  EXPECT_FALSE(isPlainSweepName(""));
}

TEST(SweepSpec, ListValuesAreEmittedAsFlowYaml) {
  TempDir dir;
  const SweepSpec s =
      loadSweepFile(writeSweep(dir, "p.yaml", "grid:\n  target.point: [[0.8, 0.9, 0], [2.2, 0.7, 0]]\n"));
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[1].overrides[0].value, "[2.2, 0.7, 0]");
  const Config c = loadSweepRunConfig(s, s.runs[1]);
  EXPECT_DOUBLE_EQ(c.target.point.x(), 2.2);
  EXPECT_EQ(configValueText(c, "target.point"), "[2.2, 0.7, 0]");
  EXPECT_EQ(configValueText(c, "controller.damping"), "0.05");    // schema default, not in the base
  EXPECT_EQ(configValueText(c, "controller.method"), "inverse");  // from the base file
}

TEST(SweepSpec, UnknownConfigKeyNamesFileLineAndTheNearestKey) {
  TempDir dir;
  const std::string path = writeSweep(dir, "bad.yaml", "grid:\n  controller.gian: [1, 10]\n");
  const std::string e = errorOf([&] { loadSweepFile(path); });
  EXPECT_NE(e.find("bad.yaml:3:3"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.gian"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'controller.gain'"), std::string::npos) << e;
}

TEST(SweepSpec, UnknownTopLevelAndRunKeysAreErrors) {
  TempDir dir;
  std::string e = errorOf([&] { loadSweepFile(writeSweep(dir, "a.yaml", "gird: {controller.gain: [1]}\n")); });
  EXPECT_NE(e.find("a.yaml:2:1"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'grid'"), std::string::npos) << e;
  e = errorOf([&] { loadSweepFile(writeSweep(dir, "b.yaml", "runs:\n  - {lable: x}\n")); });
  EXPECT_NE(e.find("b.yaml:3:6"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'label'"), std::string::npos) << e;
}

TEST(SweepSpec, BadValueIsReportedAtItsSweepFileLineWithTheRun) {
  TempDir dir;
  const SweepSpec s = loadSweepFile(writeSweep(dir, "v.yaml", "grid:\n  controller.gain: [1, -10]\n"));
  EXPECT_NO_THROW(loadSweepRunConfig(s, s.runs[0]));
  const std::string e = errorOf([&] { loadSweepRunConfig(s, s.runs[1]); });
  EXPECT_NE(e.find("v.yaml:3:24: run 1 (gain=-10)"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(SweepSpec, RankByMustBeAMetric) {
  TempDir dir;
  // Which metrics a sweep has depends on its runs: checked once they are loaded, before any runs.
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "k.yaml", "rank_by: rms_position_error\n"));
  const std::string e = errorOf([&] { runSweep(spec, SweepSettings{}); });
  EXPECT_NE(e.find("k.yaml:2:10: key 'rank_by'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'rms_position_error_m'"), std::string::npos) << e;
  EXPECT_EQ(loadSweepFile(writeSweep(dir, "k2.yaml", "rank_by: settle_time_s\n")).rank_by, "settle_time_s");
}

TEST(SweepSpec, GridValuesMustBeNonEmptyLists) {
  TempDir dir;
  EXPECT_NE(errorOf([&] {
              loadSweepFile(writeSweep(dir, "a.yaml", "grid: {controller.gain: 10}\n"));
            }).find("list of alternatives"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              loadSweepFile(writeSweep(dir, "b.yaml", "grid: {controller.gain: []}\n"));
            }).find("list of alternatives"),
            std::string::npos);
}

TEST(SweepSpec, AKeyVariedByRunsAndGridIsAnError) {
  TempDir dir;
  const std::string e = errorOf([&] {
    loadSweepFile(writeSweep(dir, "c.yaml", "runs: [{set: {controller.gain: 2}}]\ngrid: {controller.gain: [1, 10]}\n"));
  });
  EXPECT_NE(e.find("set both by a run"), std::string::npos) << e;
}

TEST(SweepSpec, CommandLineSetAppliesToAllRunsButNotToVariedKeys) {
  TempDir dir;
  const std::string path = writeSweep(dir, "s.yaml", "grid: {controller.gain: [1, 10]}\n");
  const SweepSpec s = loadSweepFile(path, {"sim.duration=0.5"});
  EXPECT_DOUBLE_EQ(loadSweepRunConfig(s, s.runs[1]).sim.duration, 0.5);
  EXPECT_NE(errorOf([&] { loadSweepFile(path, {"controller.gain=3"}); }).find("varied by the sweep"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadSweepFile(path, {"sim.durration=3"}); }).find("did you mean 'sim.duration'"),
            std::string::npos);
}

TEST(SweepSpec, MissingBaseIsAnError) {
  TempDir dir;
  testing::writeText(dir / "m.yaml", "grid: {controller.gain: [1]}\n");
  EXPECT_NE(errorOf([&] { loadSweepFile(dir / "m.yaml"); }).find("m.yaml:1:1: key 'base': missing: the base config"),
            std::string::npos);
  testing::writeText(dir / "n.yaml", "base: nosuch.yaml\n");
  EXPECT_NE(errorOf([&] { loadSweepFile(dir / "n.yaml"); }).find("n.yaml:1:7: key 'base'"), std::string::npos);
}

TEST(SweepSpec, BaseIsRelativeToTheSweepFile) {
  const SweepSpec s = loadSweepFile(testing::repoPath("configs/sweeps/tracking_gain.yaml"));
  EXPECT_EQ(s.base_path, testing::repoPath("configs/planar2_tracking.yaml"));
  EXPECT_EQ(s.base_written, "../planar2_tracking.yaml");
  EXPECT_EQ(s.runs.size(), 4u);
}

TEST(SweepSpec, FingerprintIsStableAndFollowsTheRuns) {
  TempDir dir;
  const std::string a = writeSweep(dir, "a.yaml", "grid: {controller.gain: [1, 10]}\n");
  const std::string b = writeSweep(dir, "b.yaml", "grid: {controller.gain: [1, 11]}\n");
  EXPECT_EQ(loadSweepFile(a).fingerprint, loadSweepFile(a).fingerprint);
  EXPECT_EQ(loadSweepFile(a).fingerprint.size(), 16u);
  EXPECT_NE(loadSweepFile(a).fingerprint, loadSweepFile(b).fingerprint);
  EXPECT_NE(loadSweepFile(a).fingerprint, loadSweepFile(a, {"sim.duration=1"}).fingerprint);
}

// The base's MJCF model is part of what determines the results: editing it changes the
// fingerprint (so merge refuses shards run against different models).
TEST(SweepSpec, FingerprintFollowsTheBaseModelFile) {
  TempDir dir;
  const std::string model = readText(repoPath("mjcf/planar2.xml"));
  writeText(dir / "arm.xml", model);
  std::string base = readText(repoPath("configs/planar2_tracking.yaml"));
  const std::string from = "mjcf: ../mjcf/planar2.xml";
  ASSERT_NE(base.find(from), std::string::npos);
  base.replace(base.find(from), from.size(), "mjcf: arm.xml");
  writeText(dir / "base.yaml", base);
  writeText(dir / "s.yaml", "base: base.yaml\ngrid: {controller.gain: [1, 10]}\n");
  const std::string before = loadSweepFile(dir / "s.yaml").fingerprint;
  EXPECT_EQ(loadSweepFile(dir / "s.yaml").fingerprint, before);
  writeText(dir / "arm.xml", model + "<!-- edited -->\n");
  EXPECT_NE(loadSweepFile(dir / "s.yaml").fingerprint, before);
}

TEST(SweepSpec, ShardsPartitionTheRuns) {
  const Shard s = parseShard("1/3");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.text(), "1/3");
  std::multiset<size_t> seen;
  for (int i = 0; i < 3; ++i) {
    const Shard sh = parseShard(std::to_string(i) + "/3");
    for (size_t run = 0; run < 10; ++run) {
      if (sh.contains(run)) seen.insert(run);
    }
  }
  EXPECT_EQ(seen.size(), 10u);
  for (size_t run = 0; run < 10; ++run) EXPECT_EQ(seen.count(run), 1u);
  for (const char* bad : {"3/3", "-1/3", "1/0", "1", "a/b", "1/3x", ""}) {
    EXPECT_THROW(parseShard(bad), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace vmsim
