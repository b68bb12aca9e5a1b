// vmsim replay and vmsim export: a finished run rendered again from its log gives the frames
// `vmsim render` drew while it ran (byte-identical PNGs), for an arm on a fixed base (pose
// task: the orientation axes come from the logged quaternions) and a wheeled base (wheels,
// vehicle quaternion, tracking camera); export writes one MuJoCo keyframe per step that
// MuJoCo itself loads into the model.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "tests/app/cli_test_support.h"

namespace vmsim {
namespace {

using testing::repoPath;
using testing::runVmsim;
namespace fs = std::filesystem;

std::string replayCliDir(const std::string& name) { return testing::freshTempDir("replay_cli", name); }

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

}  // namespace
}  // namespace vmsim
