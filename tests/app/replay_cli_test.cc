// vmsim replay and vmsim export: a finished run rendered again from its log gives the frames
// `vmsim render` drew while it ran (byte-identical PNGs), for an arm on a fixed base (pose
// task: the orientation axes come from the logged quaternions) and a wheeled base (wheels,
// vehicle quaternion, tracking camera); export writes one MuJoCo keyframe per step that
// MuJoCo itself loads into the model.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <signal.h>
#include <sys/stat.h>

#include "tests/app/cli_test_support.h"

namespace vmsim {
namespace {

using testing::repoPath;
using testing::runVmsim;
namespace fs = std::filesystem;

std::string replayCliDir(const std::string& name) { return testing::freshTempDir("replay_cli", name); }

const std::string kPlanarRun = repoPath("configs/planar2_tracking.yaml");
const std::string kQuick = " --fps 1 --size 16x16 --png --no-shadows -q";  // a replay of few, tiny frames

// A finished 1 s run of the planar arm (101 rows, 0.01 s apart), copied into a fresh directory.
// The original is made once per test process, in a directory of the first test's own (CTest runs
// the tests of this file in parallel processes).
std::string finishedRun(const std::string& name) {
  static const std::string original = [] {
    const std::string d =
        replayCliDir(std::string("original_of_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto r = runVmsim("run " + kPlanarRun + " --set sim.duration=1 -q --out " + d);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  const std::string d = replayCliDir(name);
  fs::remove_all(d);
  fs::copy(original, d, fs::copy_options::recursive);
  return d;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The error line of a command's output ("" when it has none).
std::string errorLine(const std::string& output) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find(": error: ");
    if (at != std::string::npos) return line.substr(at + 9);
  }
  return "";
}

// replay and export of `dir` both exit 2 with the same message, which contains `expected`.
void expectBothRefuse(const std::string& dir, const std::string& expected) {
  const auto replay = testing::runShell("timeout 60 " + std::string(VMSIM_BINARY) + " replay " + dir + kQuick);
  const auto exported = testing::runShell("timeout 60 " + std::string(VMSIM_BINARY) + " export " + dir +
                                          " --keyframes " + dir + "/../keys.xml");
  EXPECT_EQ(replay.exit_code, 2) << replay.output;
  EXPECT_EQ(exported.exit_code, 2) << exported.output;
  EXPECT_NE(replay.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << replay.output;
  EXPECT_EQ(errorLine(replay.output), errorLine(exported.output));
  EXPECT_FALSE(fs::exists(dir + "/frames")) << "a refused replay writes nothing";
}

TEST(ReplayCli, FramesEqualThoseOfRenderForTheSameRun) {
  for (const char* config : {"default.yaml", "wheeled_dynamic.yaml"}) {
    const std::string d = replayCliDir(std::string("render_") + config),
                      d2 = replayCliDir(std::string("replay_") + config);
    const std::string args = " --set sim.duration=0.4 --fps 10 --size 96x64 --png --no-shadows -q";
    const auto r = runVmsim("render " + repoPath(std::string("configs/") + config) + args + " --out " + d);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto p = runVmsim("replay " + d + " --fps 10 --size 96x64 --png --no-shadows --out " + d2);
    ASSERT_EQ(p.exit_code, 0) << p.output;
    EXPECT_NE(p.output.find("4 frames"), std::string::npos) << p.output;
    for (int i = 0; i < 4; ++i) {
      const std::string f = "/frames/frame_00000" + std::to_string(i) + ".png";
      ASSERT_TRUE(fs::is_regular_file(d2 + f)) << config << f;
      EXPECT_EQ(testing::readFileText(d + f), testing::readFileText(d2 + f)) << config << f;
    }
  }
}

TEST(ReplayCli, ADirectoryWithoutARunIsBadInput) {
  const std::string d = replayCliDir("empty");
  const auto r = runVmsim("replay " + d + " --png");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("config.effective.yaml"), std::string::npos) << r.output;
  const auto e = runVmsim("export " + d + " --keyframes " + d + "/k.xml");
  EXPECT_EQ(e.exit_code, 2) << e.output;
}

TEST(ExportCli, KeyframesLoadIntoTheModelWithTheLoggedJointAngles) {
  const std::string d = replayCliDir("export");
  const auto r = runVmsim("run " + repoPath("configs/planar_dls_inside.yaml") + " --set sim.duration=1 -q --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto e = runVmsim("export " + d + " --keyframes " + d + "/keys.xml --every 0.5");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("3 keyframes"), std::string::npos) << e.output;  // t = 0, 0.5, 1
  // MuJoCo loads the model with the keys included; key 1 holds the log's q at t = 0.5.
  fs::copy_file(repoPath("mjcf/planar2.xml"), d + "/model.xml");
  std::string xml = testing::readFileText(d + "/model.xml");
  xml.replace(xml.rfind("</mujoco>"), 9, "<include file=\"keys.xml\"/>\n</mujoco>");
  std::ofstream(d + "/model.xml") << xml;
  char err[1000] = "";
  mjModel* m = mj_loadXML((d + "/model.xml").c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(m, nullptr) << err;
  ASSERT_EQ(m->nkey, 3);
  EXPECT_DOUBLE_EQ(m->key_time[1], 0.5);
  std::istringstream log(testing::readFileText(d + "/log.csv"));
  std::string header, line;
  std::getline(log, header);
  for (int k = 0; k <= 50; ++k) std::getline(log, line);  // row of t = 0.5 (dt = 0.01 s)
  std::vector<std::string> names, values;
  std::stringstream hs(header), ls(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  for (std::string c; std::getline(ls, c, ',');) values.push_back(c);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "q_theta1") {
      EXPECT_DOUBLE_EQ(m->key_qpos[1 * m->nq + 0], std::stod(values[i]));
    }
    if (names[i] == "q_theta2") {
      EXPECT_DOUBLE_EQ(m->key_qpos[1 * m->nq + 1], std::stod(values[i]));
    }
  }
  mj_deleteModel(m);
}

// A model with joints off the controlled chain (the Panda's fingers, held by their actuator in
// dynamic mode, so they move a little): the log holds their positions (uncontrolled_q_<joint>)
// and the exported keys carry them, so a replay puts the whole configuration back.
TEST(ExportCli, KeysHoldTheLoggedPositionsOfUncontrolledJoints) {
  const std::string d = replayCliDir("export_fingers");
  const auto r = runVmsim("run " + repoPath("configs/panda_dynamic.yaml") + " --set sim.duration=0.5 -q --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto e = runVmsim("export " + d + " --keyframes " + d + "/keys.xml --every 0");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  char err[1000] = "";
  mjModel* m = mj_loadXML(repoPath("mjcf/panda.xml").c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(m, nullptr) << err;
  const int finger = mj_name2id(m, mjOBJ_JOINT, "finger_joint1");
  ASSERT_GE(finger, 0);
  const int adr = m->jnt_qposadr[finger], nq = m->nq;
  mj_deleteModel(m);
  // The last row of the log and the last key's qpos.
  std::istringstream log(testing::readFileText(d + "/log.csv"));
  std::string header, line, last;
  std::getline(log, header);
  while (std::getline(log, line)) last = line;
  std::vector<std::string> names, values;
  std::stringstream hs(header), ls(last);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  for (std::string c; std::getline(ls, c, ',');) values.push_back(c);
  const auto col = std::find(names.begin(), names.end(), "uncontrolled_q_finger_joint1");
  ASSERT_NE(col, names.end()) << header;
  const double logged = std::stod(values[static_cast<std::size_t>(col - names.begin())]);
  const std::string keys = testing::readFileText(d + "/keys.xml");
  const std::size_t q = keys.rfind("qpos=\"");
  ASSERT_NE(q, std::string::npos) << keys;
  std::istringstream qs(keys.substr(q + 6, keys.find('"', q + 6) - q - 6));
  std::vector<double> qpos;
  for (double v; qs >> v;) qpos.push_back(v);
  ASSERT_EQ(qpos.size(), static_cast<std::size_t>(nq));
  EXPECT_DOUBLE_EQ(qpos[static_cast<std::size_t>(adr)], logged);
  EXPECT_NE(logged, 0.04);  // the held finger moved from its keyframe value: the column is not a constant
}

// replay and export render or export the config's run from the log's states: a log that is not
// that run's (another duration, control period or model; cut short; another summary) is bad
// input naming the log's line, what the config implies there and the key (replay used to render
// a 60 s config beside a 1 s log as 60 frames of the last state, exit 0).
TEST(ReplayCli, ALogThatIsNotOfItsConfigIsBadInputForReplayAndExport) {
  struct Case {
    const char* file;
    std::regex from;
    std::string to, expected;
  };
  const std::vector<Case> cases = {
      {"config.effective.yaml", std::regex("  duration: 1\n"), "  duration: 60\n",
       "log.csv:102: the log ends at t = 1 s, but the run ended ok (DIR/summary.json: key 'status': 'ok') and a run "
       "of DIR/config.effective.yaml ends at sim.duration = 60 s (DIR/config.effective.yaml:LINE:13: key "
       "'sim.duration')"},
      {"config.effective.yaml", std::regex("  timestep: 0.002\n"), "  timestep: 0.001\n",
       "log.csv:3: column 't': 0.01 s, but a run of DIR/config.effective.yaml logs its row 2 at t = 0.005 s"},
      {"log.csv", std::regex("(^|\n)[^,\n]*,"), "$1", "log.csv:1: the columns are not those a run of "},  // no t
      {"log.csv", std::regex("\n(1,[^,]*,[^,]*),[^\n]*\n$"), "\n$1\n", "log.csv:102: 3 fields, the header has 27"},
      {"summary.json", std::regex("\"control_ticks\": 101"), "\"control_ticks\": 51",
       "log.csv:102: the log has 101 rows, but DIR/summary.json says the run had 51 control ticks"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expected);
    const std::string d = finishedRun("mismatch");
    const std::string path = d + "/" + c.file;
    const std::string before = testing::readFileText(path);
    const std::string after = std::regex_replace(before, c.from, c.to);
    ASSERT_NE(before, after) << "the edit did not apply";
    writeText(path, after);
    // LINE: the edited line's number in the file (the effective config's layout is not the test's concern)
    std::string expected = c.expected;
    if (expected.find("LINE") != std::string::npos) {
      const auto edited = after.begin() + static_cast<long>(after.find(c.to));
      expected =
          std::regex_replace(expected, std::regex("LINE"), std::to_string(std::count(after.begin(), edited, '\n') + 1));
    }
    expectBothRefuse(d, std::regex_replace(expected, std::regex("DIR"), d));
  }
}

// Every input is a regular file of bounded size: a FIFO as summary.json hung replay.
TEST(ReplayCli, InputsThatAreNotRegularFilesOrTooLargeAreBadInput) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"summary.json", "summary.json: cannot read the run summary: it is not a regular file (a FIFO / pipe)"},
      {"log.csv", "log.csv: cannot read the run's log: it is a directory"},
      {"config.effective.yaml",
       "config.effective.yaml: cannot read the config file: it is not a regular file (a character device)"},
      {"big summary.json", "summary.json: cannot read the run summary: it is 68157440 bytes, more than the 64 MiB"},
      {"big log.csv", "log.csv: it is 10485760 bytes, more than the "},
  };
  for (const auto& [what, expected] : cases) {
    SCOPED_TRACE(what);
    const std::string d = finishedRun("special");
    const std::string file = d + "/" + what.substr(what.find(' ') + 1);
    fs::remove(file);
    if (what == "summary.json") {
      ASSERT_EQ(mkfifo(file.c_str(), 0644), 0);
    }
    if (what == "log.csv") fs::create_directory(file);
    if (what == "config.effective.yaml") fs::create_symlink("/dev/zero", file);
    if (what.rfind("big ", 0) == 0) {
      std::ofstream(file).put('{');
      fs::resize_file(file, what == "big log.csv" ? 10u << 20 : 65u << 20);  // sparse
    }
    expectBothRefuse(d, d + "/" + expected);
  }
}

// summary.json is checked as strictly as a config: exit 2 with its line, never the JSON
// library's exception text with exit 1.
TEST(ReplayCli, AMalformedSummaryIsBadInputNamingItsLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\n  \"status\": \"ok\",\n  \"reason\": \"\"", "summary.json:3:"},
      {"{\"status\": 5}", "summary.json:1:2: key 'status': '5' is not valid; choices are: ok, diverged, cancelled"},
      {"{\"status\": \"ok\", \"control_ticks\": -3}", "summary.json:1:18: key 'control_ticks': '-3' is not a whole"},
      {"[1, 2]", "summary.json:1:1: expected a JSON object, got a JSON array"},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    const std::string d = finishedRun("summary");
    writeText(d + "/summary.json", text);
    expectBothRefuse(d, d + "/" + expected);
  }
}

// replay and export take the run directory's lock: a render or run still writing it (its new
// config.effective.yaml beside the earlier run's log) is refused, not mixed into a wrong video.
TEST(ReplayCli, ARunDirectoryThatIsBeingWrittenIsRefused) {
  const std::string d = finishedRun("locked");
  const pid_t writer = testing::spawnVmsim(
      {"run", kPlanarRun, "--out", d, "-q", "--set", "sim.duration=3600", "--set", "output.log_every=20"},
      d + "/../locked_writer.txt");
  ASSERT_GT(writer, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!testing::hasFileStartingWith(d, "log.csv.tmp.") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const std::string locked = "run directory " + d + ": another vmsim process (pid " + std::to_string(writer) + ")";
  const auto replay = runVmsim("replay " + d + " --fps 0.1 --size 16x16 --png --no-shadows -q");
  const auto exported = runVmsim("export " + d + " --keyframes " + d + "/../locked_keys.xml");
  kill(writer, SIGINT);
  EXPECT_EQ(testing::waitVmsim(writer, 120).exit_code, 130);
  EXPECT_EQ(replay.exit_code, 2) << replay.output;
  EXPECT_NE(replay.output.find(locked), std::string::npos) << replay.output;
  EXPECT_EQ(exported.exit_code, 2) << exported.output;
  EXPECT_NE(exported.output.find(locked), std::string::npos) << exported.output;
}

// export never writes over what it reads or over a run's outputs (it replaced the finished
// log.csv with XML, exit 0); replay writes its video only into the run's own directory or one
// without another run.
TEST(ExportCli, NeverWritesOverItsInputsOrARunsOutputs) {
  const std::string dir = replayCliDir("overwrite");
  fs::copy_file(repoPath("mjcf/planar2.xml"), dir + "/arm.xml");
  writeText(dir + "/arm.yaml",
            std::regex_replace(testing::readFileText(kPlanarRun), std::regex("\\.\\./mjcf/planar2"), "arm"));
  const std::string d = dir + "/run", other = dir + "/other";
  ASSERT_EQ(runVmsim("run " + dir + "/arm.yaml --set sim.duration=0.2 -q --out " + d).exit_code, 0);
  ASSERT_EQ(runVmsim("run " + kPlanarRun + " --set sim.duration=0.1 -q --out " + other).exit_code, 0);
  const std::vector<std::string> kept = {d + "/log.csv",   d + "/summary.json", d + "/config.effective.yaml",
                                         dir + "/arm.xml", other + "/log.csv",  other + "/summary.json"};
  std::vector<std::string> before;
  for (const std::string& f : kept) before.push_back(testing::readFileText(f));
  for (const std::string& target :
       {d + "/log.csv", d + "/summary.json", d + "/config.effective.yaml", d + "/.vmsim.lock", dir + "/arm.xml",
        other + "/log.csv", d + "/video.mp4", d + "/frames/frame_000001.png", d}) {
    const auto r = runVmsim("export " + d + " --keyframes " + target);
    EXPECT_EQ(r.exit_code, 2) << target << "\n" << r.output;
    EXPECT_NE(r.output.find("--keyframes " + target + ": "), std::string::npos) << r.output;
  }
  const auto replay = runVmsim("replay " + d + " --out " + other + kQuick);
  EXPECT_EQ(replay.exit_code, 2) << replay.output;
  EXPECT_NE(replay.output.find("--out " + other + ": holds another run's outputs"), std::string::npos) << replay.output;
  EXPECT_FALSE(fs::exists(other + "/frames"));
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(testing::readFileText(kept[i]), before[i]) << kept[i];
  EXPECT_FALSE(fs::exists(d + "/video.mp4"));
}

// Keys MuJoCo loads whatever the tick spacing: names unique when ticks are under 1 ms apart
// (all were "t=0.000"), non-finite states left out and counted; --every is finite and >= 0.
TEST(ExportCli, KeysAreUniqueAndFiniteSoMujocoLoadsThem) {
  const std::string d = replayCliDir("fast_ticks");
  ASSERT_EQ(runVmsim("run " + kPlanarRun +
                     " --set sim.duration=0.01 --set sim.timestep=0.0002 --set sim.control_every=1 -q --out " + d)
                .exit_code,
            0);
  // An older vmsim logged a posture q of 1e308 as inf: its last row.
  const std::string log = testing::readFileText(d + "/log.csv");
  const std::size_t last = log.rfind('\n', log.size() - 2) + 1;
  const std::string row = log.substr(last);
  std::vector<std::string> fields;
  std::stringstream rs(row.substr(0, row.size() - 1));
  for (std::string f; std::getline(rs, f, ',');) fields.push_back(f);
  fields[17] = "inf";  // q_theta1
  std::string edited;
  for (const std::string& f : fields) edited += (edited.empty() ? "" : ",") + f;
  writeText(d + "/log.csv", log.substr(0, last) + edited + "\n");
  const auto e = runVmsim("export " + d + " --keyframes " + d + "/keys.xml --every 0");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("50 keyframes"), std::string::npos) << e.output;
  EXPECT_NE(e.output.find("1 rows due a key have a non-finite state (the first at t = 0.01 s)"), std::string::npos)
      << e.output;
  fs::copy_file(repoPath("mjcf/planar2.xml"), d + "/model.xml");
  std::string xml = testing::readFileText(d + "/model.xml");
  xml.replace(xml.rfind("</mujoco>"), 9, "<include file=\"keys.xml\"/>\n</mujoco>");
  writeText(d + "/model.xml", xml);
  char err[1000] = "";
  mjModel* m = mj_loadXML((d + "/model.xml").c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(m, nullptr) << err;
  EXPECT_EQ(m->nkey, 50);
  mj_deleteModel(m);
  for (const char* every : {"nan", "inf", "-1", "1e7"}) {
    const auto r = runVmsim("export " + d + " --keyframes " + d + "/bad.xml --every " + every);
    EXPECT_EQ(r.exit_code, 2) << every << "\n" << r.output;
    EXPECT_NE(r.output.find("vmsim export: error: --every "), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d + "/bad.xml"));
  }
}

}  // namespace
}  // namespace vmsim
