// The vmsim command line as a user meets it: every shipped config runs, bad input gives
// exit code 2 and a message that names the key, and inspect prints the DH Jacobian.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <thread>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "core/config/config.h"
#include "core/kinematics/geometric_jacobian.h"
#include "tests/app/cli_test_support.h"

namespace vmsim {
namespace {

using testing::repoPath;
using testing::runVmsim;
namespace fs = std::filesystem;

std::string cliDir(const std::string& name) { return testing::freshTempDir("cli", name); }

// Writes `yaml` to `path` and expects `vmsim check` to refuse it: exit 2 and `expected` in
// its message.
void expectCheckRefuses(const std::string& path, const std::string& yaml, const std::string& expected) {
  std::ofstream(path) << yaml;
  const auto r = runVmsim("check " + path);
  EXPECT_EQ(r.exit_code, 2) << yaml << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
}

TEST(Cli, EveryShippedConfigRunsAndWritesItsOutputs) {
  std::vector<fs::path> configs;
  for (const auto& e : fs::directory_iterator(repoPath("configs"))) {
    if (e.path().extension() == ".yaml") configs.push_back(e.path());
  }
  std::sort(configs.begin(), configs.end());
  ASSERT_GE(configs.size(), 10u);
  for (const fs::path& c : configs) {
    const std::string out = cliDir("cfg_" + c.stem().string());
    const auto r = runVmsim("run " + c.string() + " --out " + out + " -q");
    EXPECT_EQ(r.exit_code, 0) << c << "\n" << r.output;
    EXPECT_TRUE(fs::exists(out + "/log.csv")) << c;
    std::ifstream in(out + "/summary.json");
    const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(s.is_discarded()) << c;
    EXPECT_EQ(s["status"], "ok") << c;
    EXPECT_TRUE(s["rms_position_error_m"].is_number()) << c;
    // Its config.effective.yaml repeats the run: the same log.csv, byte for byte.
    const auto again = runVmsim("run " + out + "/config.effective.yaml --out " + out + "/again -q");
    EXPECT_EQ(again.exit_code, 0) << c << "\n" << again.output;
    EXPECT_EQ(testing::readFileText(out + "/log.csv"), testing::readFileText(out + "/again/log.csv"))
        << c << ": config.effective.yaml gives another log";
  }
}

TEST(Cli, DefaultRunNeedsNoArguments) {
  const std::string out = cliDir("default");
  const auto r = runVmsim("run --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("status        ok"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("position err  rms"), std::string::npos) << r.output;
}

TEST(Cli, BadConfigsExitWithCodeTwoAndNameTheKey) {
  const std::string dir = cliDir("bad");
  const std::string mjcf = repoPath("mjcf/planar2.xml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"model:\n  mjcf: " + mjcf + "\ncontroller:\n  gian: 3\n",
       "bad.yaml:4:3: key 'controller.gian': unknown key 'controller.gian' (did you mean 'controller.gain'?)"},
      {"model:\n  mjcf: " + mjcf + "\nsim:\n  mode: fast\n", "'fast' is not valid; choices are: kinematic, dynamic"},
      {"model:\n  mjcf: " + mjcf + "\nsim:\n  duration: -1\n",
       "key 'sim.duration': value -1 is out of range; allowed: > 0 and <= 3600 [s]"},
      {"model:\n  mjcf: " + mjcf + "\n  site: hand\n", "site 'hand' not found"},
      {"model:\n  mjcf: missing.xml\n", "missing.xml' does not exist"},
      {"model: [unclosed\n", "YAML syntax error"},
  };
  for (const auto& [yaml, expected] : cases) {
    std::ofstream(dir + "/bad.yaml") << yaml;
    const auto r = runVmsim("run " + dir + "/bad.yaml --out " + dir + "/out");
    EXPECT_EQ(r.exit_code, 2) << yaml << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
    const auto c = runVmsim("check " + dir + "/bad.yaml");
    EXPECT_EQ(c.exit_code, 2) << yaml << c.output;
  }
  const auto s = runVmsim("run --set controller.method=magic --out " + dir + "/out");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.output.find("--set controller.method=magic: key 'controller.method'"), std::string::npos) << s.output;
  const auto missing = runVmsim("run /nonexistent.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent.yaml"), std::string::npos);
  const auto unknown_cmd = runVmsim("fly");
  EXPECT_EQ(unknown_cmd.exit_code, 2);
}

TEST(Cli, DivergedRunExitsWithCodeOne) {
  const auto r = runVmsim("run " + repoPath("configs/planar_dls_outside.yaml") +
                          " --set sim.divergence_error=0.3 --out " + cliDir("div"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("diverged"), std::string::npos) << r.output;
}

// Ctrl-C on a long run: exit 130, and what was asked for is there and whole: log.csv with
// every tick up to the stop (complete lines, t increasing by the control period), a summary
// with status "cancelled", and no temporary file left behind.
TEST(Cli, CtrlCStopsARunAndWritesWholeOutputs) {
  const std::string out = cliDir("sigint");
  const int code = testing::interruptVmsim(
      {"run", repoPath("configs/uvms_dynamic.yaml"), "--set", "sim.duration=3600", "--out", out}, out + ".stderr",
      [&] { return testing::hasFileStartingWith(out, "log.csv.tmp"); });  // the run loop has started
  EXPECT_EQ(code, 130);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".vmsim.lock", "config.effective.yaml", "log.csv",
                                             "summary.json"}));  // the --out lock stays
  std::ifstream in(out + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(s.is_discarded());
  EXPECT_EQ(s["status"], "cancelled");
  const double t_end = s["sim_time_s"].get<double>();
  EXPECT_GT(t_end, 0.0);
  EXPECT_LT(t_end, 3600.0);
  std::ifstream log(out + "/log.csv");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const long rows = static_cast<long>(std::count(text.begin(), text.end(), '\n')) - 1;  // minus the header
  EXPECT_EQ(rows, s["control_ticks"].get<long>());
  EXPECT_NEAR(static_cast<double>(rows - 1) * 0.01, t_end, 1e-9);  // ticks at k * 0.01 s, k = 0 .. rows-1
}

// SIGTERM or SIGINT at start-up used to find no handler (it was installed only when a run
// began): the default action killed vmsim (SIGTERM: 143, not the documented 130). main now
// installs it first. To signal during start-up on any machine, vmsim's stdout is a full pipe
// nobody reads: it cannot get past its first output line.
TEST(Cli, ASignalAtStartUpExits130) {
  const std::string dir = cliDir("startup_signal");
  for (int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(sig);
    int fds[2];
    ASSERT_EQ(pipe2(fds, O_NONBLOCK | O_CLOEXEC), 0);
    const std::string fill(4096, 'x');
    while (::write(fds[1], fill.data(), fill.size()) > 0) {
    }
    ASSERT_EQ(fcntl(fds[1], F_SETFL, 0), 0);  // blocking again: vmsim's first write blocks
    const pid_t pid = testing::spawnVmsim({"check", repoPath("configs/default.yaml")}, dir + "/stderr.txt", fds[1]);
    ASSERT_GT(pid, 0);
    // Right once it catches the signal (main's first step), else after 2 s (a vmsim that does not).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!testing::catchesSignal(pid, sig) && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(pid, sig);
    const testing::Ending e = testing::waitVmsim(pid, 30);
    close(fds[0]);
    close(fds[1]);
    EXPECT_EQ(e.signal, 0) << "killed by signal " << e.signal;
    EXPECT_EQ(e.exit_code, 130);
  }
}

// A second Ctrl-C aborts at once: exit 130, and the temporary files being written are
// removed (it used to kill vmsim the default way, leaving log.csv.tmp.<pid>); render's ffmpeg
// is stopped too, so its video.mp4.tmp.* file is not written on.
TEST(Cli, ASecondCtrlCAbortsAndLeavesNoTemporaryFile) {
  struct Case {
    std::vector<std::string> args;
    std::string started;  // the prefix of the temporary file that shows the run is under way
  };
  const std::string out = cliDir("second_sigint");
  std::vector<Case> cases = {
      {{"run", repoPath("configs/planar2_tracking.yaml"), "--set", "sim.duration=3000", "--out", out + "/run"},
       "log.csv.tmp"}};
  if (std::system("command -v ffmpeg > /dev/null") == 0) {
    cases.push_back({{"render", repoPath("configs/planar2_tracking.yaml"), "--set", "sim.duration=600", "--size",
                      "640x480", "-q", "--out", out + "/render"},
                     "video.mp4.tmp."});
  }
  for (const Case& c : cases) {
    const std::string dir = c.args[c.args.size() - 1];
    SCOPED_TRACE(dir);
    const pid_t pid = testing::spawnVmsim(c.args, out + "/stderr.txt");
    ASSERT_GT(pid, 0);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!testing::hasFileStartingWith(dir, c.started) && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(testing::hasFileStartingWith(dir, c.started));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // well into the work
    kill(pid, SIGINT);
    // The second only once the first was handled (two pending SIGINTs would merge into one):
    // render is then finishing its video, run its log, with their temporary files open.
    const auto handled = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (testing::readFileText(out + "/stderr.txt").find("interrupted") == std::string::npos &&
           std::chrono::steady_clock::now() < handled) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    kill(pid, SIGINT);
    const testing::Ending e = testing::waitVmsim(pid, 60);
    EXPECT_EQ(e.signal, 0) << "killed by signal " << e.signal;
    EXPECT_EQ(e.exit_code, 130);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a surviving ffmpeg would write on
    for (const auto& f : fs::directory_iterator(dir)) {
      const std::string name = f.path().filename().string();
      EXPECT_TRUE(name.find(".tmp.") == std::string::npos && name.find(".part") == std::string::npos)
          << "left: " << name;
    }
  }
}

TEST(Cli, CheckValidatesWithoutWriting) {
  const auto r = runVmsim("check " + repoPath("configs/default.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ok (6 DOFs"), std::string::npos) << r.output;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* cmd : {"", "run ", "check ", "inspect ", "bench ", "schema ", "mjcf ", "render ", "plot ", "sweep ",
                          "merge ", "bench-sweep "}) {
    const auto r = runVmsim(std::string(cmd) + "--help");
    EXPECT_EQ(r.exit_code, 0) << cmd << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << cmd << r.output;
  }
}

// The benchmark commands run on a vehicle model and a sweep and print their figures (the
// figures themselves are measured, not asserted: see README / docs).
// Figures are never asserted; what is: the bare baseline replays the run's own physics steps
// A config with a vehicle_altitude or obstacle task: the controller tick is measured with the
// sensors' readings the run gives it (without them the task's precondition stops the bench).
TEST(Cli, BenchmarkOfSensedTaskConfigsMeasuresTheirTick) {
  for (const char* c : {"configs/arm7_obstacle.yaml", "configs/uvms_seabed.yaml"}) {
    const auto b = runVmsim("bench " + repoPath(c) + " --seconds 0.05 --repeat 1");
    ASSERT_EQ(b.exit_code, 0) << c << "\n" << b.output;
    EXPECT_NE(b.output.find("per tick: controller"), std::string::npos) << c << "\n" << b.output;
  }
}

// and inputs to the run's final qpos (wheeled_dynamic: within 2.2e-16, one rounding), the
// ratios are numbers, and with KDL both sides of the tick comparison agree on the Jacobian and
// the command.
TEST(Cli, BenchmarkCommandsRunAndPrintTheirFigures) {
  const auto b = runVmsim("bench " + repoPath("configs/wheeled_dynamic.yaml") + " --seconds 0.05 --repeat 1 --tick");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const char* s :
       {"bare mj_step", "closed loop, no log", "log.csv every tick", "x bare", "per tick: controller", "logged"}) {
    EXPECT_NE(b.output.find(s), std::string::npos) << s << "\n" << b.output;
  }
  std::smatch replay;
  ASSERT_TRUE(std::regex_search(b.output, replay, std::regex(R"(final qpos within ([0-9.e+-]+)\))"))) << b.output;
  EXPECT_LT(std::stod(replay[1]), 1e-12) << b.output;
  const std::regex ratio(R"(= (\d+\.\d+) x bare)");
  int ratios = 0;
  for (std::sregex_iterator it(b.output.begin(), b.output.end(), ratio), end; it != end; ++it, ++ratios) {
    EXPECT_GE(std::stod((*it)[1]), 0.0);  // a number; under a sanitizer on a busy machine it prints as 0.00
  }
  EXPECT_EQ(ratios, 4) << b.output;  // no log, log every tick: the loop, and the whole run with its set-up
  EXPECT_NE(b.output.find("whole run, set-up included"), std::string::npos) << b.output;
  std::smatch kdl;
  if (std::regex_search(b.output, kdl,
                        std::regex(R"(same Jacobian to ([0-9.e+-]+), same command to ([0-9.e+-]+)\))"))) {
    EXPECT_LT(std::stod(kdl[1]), 1e-12) << b.output;
    EXPECT_LT(std::stod(kdl[2]), 1e-9) << b.output;
  } else {
    EXPECT_NE(b.output.find("built without Orocos KDL"), std::string::npos) << b.output;
  }
  const auto s = runVmsim("bench-sweep " + repoPath("configs/sweeps/tracking_gain.yaml") + " --jobs 1,2");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  for (const char* t : {"speed-up", "MuJoCo model + data", "peak RSS growth", "each model compiled once"}) {
    EXPECT_NE(s.output.find(t), std::string::npos) << t << "\n" << s.output;
  }
}

// inspect --json prints mj_jacSite's Jacobian; it must equal the DH Jacobian of the table.
TEST(Cli, InspectJsonPrintsTheDhJacobian) {
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -0.5, 1.1, 0.2, -0.7, 0.4).finished();
  const auto r = runVmsim("inspect " + repoPath("configs/default.yaml") + " --json --q 0.3,-0.5,1.1,0.2,-0.7,0.4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  const DhChain chain(parseDhRows(YAML::LoadFile(repoPath("mjcf/arm6_dh.yaml"))["joints"], "arm6_dh.yaml"));
  const Matrix6Xd J = geometricJacobian(chain, q);
  ASSERT_EQ(j["jacobian"].size(), 6u);
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 6; ++col) EXPECT_NEAR(j["jacobian"][row][col].get<double>(), J(row, col), 1e-9);
  }
  EXPECT_EQ(j["dofs"][0], "shoulder_pan");
  EXPECT_NEAR(j["manipulability"].get<double>(), std::sqrt((J * J.transpose()).determinant()), 1e-9);
  const auto bad = runVmsim("inspect " + repoPath("configs/default.yaml") + " --q 1,2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--q has 2 values"), std::string::npos) << bad.output;
}

// The task measures are those of the task rows: for the planar 2-link arm the 2 x 2 Jacobian
// has |det J| = a1 a2 |sin theta2| (a1 = 1.0 m, a2 = 0.75 m).
TEST(Cli, InspectReportsTheTaskJacobianMeasures) {
  const auto r = runVmsim("inspect " + repoPath("configs/planar_dls_inside.yaml") + " --json --q 0.3,1.0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["task"]["space"], "planar");
  EXPECT_EQ(j["task"]["rows"], 2);
  EXPECT_NEAR(j["task"]["manipulability"].get<double>(), 1.0 * 0.75 * std::sin(1.0), 1e-9);
}

TEST(Cli, MjcfCommandWritesAModelMujocoLoads) {
  const std::string dir = cliDir("mjcf");
  const auto r = runVmsim("mjcf " + repoPath("mjcf/arm6_dh.yaml") + " --name arm6 -o " + dir + "/arm6.xml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream a(dir + "/arm6.xml"), b(repoPath("mjcf/arm6.xml"));
  const std::string generated((std::istreambuf_iterator<char>(a)), {}),
      shipped((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(generated, shipped) << "mjcf/arm6.xml is out of date: regenerate it with vmsim mjcf";
}

// The audit's injection through `vmsim mjcf`: a joint name or --name holding quotes used to
// add attributes to the model (exit 0); now both are bad input, and nothing is written.
TEST(Cli, MjcfRefusesNamesThatAreNotMjcfNames) {
  const std::string dir = cliDir("mjcf_names");
  const std::string table = dir + "/evil.yaml";
  std::ofstream(table) << "joints:\n  - {a: 0.5, name: 'j1\" range=\"0 0.001\" limited=\"true'}\n";
  const auto r = runVmsim("mjcf " + table + " -o " + dir + "/evil.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("evil.yaml:2:20: DH row 1: key 'name': joint name 'j1\" range=\"0 0.001\" limited=\"true' is "
                          "not valid; a name is"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/evil.xml"));
  const auto n = runVmsim("mjcf " + repoPath("mjcf/planar2_dh.yaml") + " --name 'arm\" x=\"1' -o " + dir + "/n.xml");
  EXPECT_EQ(n.exit_code, 2) << n.output;
  EXPECT_NE(n.output.find("--name 'arm\" x=\"1': not a valid model name; a name is 1 to 100 letters, digits"),
            std::string::npos)
      << n.output;
  EXPECT_FALSE(fs::exists(dir + "/n.xml"));
}

// Endless or special inputs: /dev/zero as a config, sweep file, DH table or model used to hang
// (memory growing ~26 MB/s); a directory as model.dh printed "basic_filebuf::underflow".
// Each is now exit 2 at once, naming the file and why. `timeout` only stops a regression
// from hanging the suite (124 would be its exit code).
TEST(Cli, DevicesAndDirectoriesAreRefusedAsInputFiles) {
  const std::string dir = cliDir("special_inputs");
  const std::string t = "timeout 60 ";
  for (const char* cmd : {"check", "run", "inspect", "render"}) {
    SCOPED_TRACE(cmd);
    const auto c = testing::runShell(t + VMSIM_BINARY + " " + cmd + " /dev/zero");
    EXPECT_EQ(c.exit_code, 2) << c.output;
    EXPECT_NE(c.output.find("/dev/zero: cannot read the config file: it is not a regular file (a character device); "
                            "vmsim reads only regular files of at most 64 MiB"),
              std::string::npos)
        << c.output;
  }
  const auto s = testing::runShell(t + VMSIM_BINARY + " sweep /dev/zero --out " + dir + "/s");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("/dev/zero: cannot read the sweep file: it is not a regular file"), std::string::npos)
      << s.output;
  const auto m = testing::runShell(t + VMSIM_BINARY + " mjcf /dev/zero");
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("/dev/zero: cannot read the DH table: it is not a regular file"), std::string::npos)
      << m.output;
  for (const std::string& model :
       {std::string("dh: /dev/zero"), "dh: " + dir, std::string("mjcf: /dev/zero"), "mjcf: " + dir}) {
    SCOPED_TRACE(model);
    std::ofstream(dir + "/c.yaml") << "model:\n  " << model << "\n";
    const auto r = testing::runShell(t + VMSIM_BINARY + " check " + dir + "/c.yaml");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("c.yaml:2:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(model.find("/dev/zero") != std::string::npos ? "is not a regular file (a character device)"
                                                                         : "is a directory"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("underflow"), std::string::npos) << r.output;
  }
}

// The audit's sim.timestep: 1e-300: the run did nothing (0 ticks, a header-only log) and
// said ok with exit 0. Now it is bad input, and nothing is written.
TEST(Cli, ATimestepWhoseTickCountOverflowsIsBadInput) {
  const std::string out = cliDir("tiny_timestep");
  const auto r =
      runVmsim("run " + repoPath("configs/planar2_tracking.yaml") + " --set sim.timestep=1e-300 --out " + out + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // The schema's lower bound on sim.timestep (1e-6 s, docs/reliability.md) refuses it first.
  EXPECT_NE(
      r.output.find("--set sim.timestep=1e-300: key 'sim.timestep': value 1e-300 is out of range; allowed: >= 1e-06"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out + "/o/log.csv"));
}

// Messages of the audit: a vehicle body missing from a DH model said "not found in ;"; a
// 97-row DH table failed inside MuJoCo's XML parser.
TEST(Cli, MessagesNameTheDhModelAndTheRowLimit) {
  const std::string dir = cliDir("dh_messages");
  std::ofstream(dir + "/veh.yaml") << "model:\n  dh: " << repoPath("mjcf/planar2_dh.yaml")
                                   << "\nvehicle:\n  type: floating\n";
  const auto r = runVmsim("check " + dir + "/veh.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("body 'vehicle' not found; bodies are:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(in the MJCF generated from the DH table " + repoPath("mjcf/planar2_dh.yaml") + ")"),
            std::string::npos)
      << r.output;
  std::ofstream table(dir + "/long.yaml");
  table << "joints:\n";
  for (int i = 0; i < 97; ++i) table << "  - {a: 0.01}\n";
  table.close();
  const auto m = runVmsim("mjcf " + dir + "/long.yaml");
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("long.yaml:2:3: key 'joints': the DH table has 97 rows; at most 96 are allowed"),
            std::string::npos)
      << m.output;
}

TEST(Cli, SchemaPrintsTheConfigReference) {
  const auto r = runVmsim("schema");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("| `controller.gain` |"), std::string::npos);
}

// Bad model files are bad input (exit 2) with the model file and its line, for run and check.
TEST(Cli, BadModelFilesExitWithCodeTwoAndNameFileAndLine) {
  const std::string dir = cliDir("badmodel");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<mujoco>\n<worldbody>\n<body>\n</worldbody>\n</mujoco>\n",
       "model.xml:3: not well-formed XML (XML_ERROR_MISMATCHED_ELEMENT)"},
      {"<mujoco>\n<include file=\"nowhere.xml\"/>\n</mujoco>\n", "model.xml:2: <include>: included file"},
      {"<mujoco>\n<worldbody>\n<body>\n<joint/>\n<geom size=\".1\" mass=\"0\"/>\n</body>\n</worldbody>\n</mujoco>\n",
       "model.xml:3: <body>: MuJoCo 2.2.2 cannot load the MJCF model: Error: mass and inertia of moving bodies must "
       "be larger than mjMINVAL"},
      {"<mujoco>\n<worldbody>\n<body>\n<joint/>\n<geom size=\".1\"/>\n</body>\n</worldbody>\n<keyframe>\n<key qpos=\"1 "
       "2\"/>\n</keyframe>\n</mujoco>\n",
       "model.xml:9: <key>"},
      {"<mujoco>\n<worldbody>\n<body gravcomp=\"1\">\n<joint/>\n<geom "
       "size=\".1\"/>\n</body>\n</worldbody>\n</mujoco>\n",
       "model.xml:3: <body>: <body gravcomp> is newer than MuJoCo 2.2.2"},
  };
  for (const auto& [xml, expected] : cases) {
    std::ofstream(dir + "/model.xml") << xml;
    std::ofstream(dir + "/run.yaml") << "model:\n  mjcf: model.xml\n";
    for (const std::string& cmd : {"run " + dir + "/run.yaml --out " + dir + "/out", "check " + dir + "/run.yaml",
                                   "inspect " + dir + "/model.xml"}) {
      const auto r = runVmsim(cmd);
      EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
      EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
      EXPECT_NE(r.output.find("vmsim_cli_badmodel/model.xml"), std::string::npos) << r.output;
    }
  }
}

// Hostile URDFs written as ROS writes them: an unknown joint type crashed inspect, check and
// run inside MuJoCo's reader (SIGSEGV); an origin of inf or 1e308 passed check and failed
// the run (exit 1); an inverted limit silently left the joint unlimited (exit 0).
TEST(Cli, HostileUrdfsExitTwoAtTheirLineForInspectCheckAndRun) {
  const std::string dir = cliDir("hostile_urdf");
  const std::string arm = testing::readFileText(repoPath("mjcf/arm3.urdf"));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = arm;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::string shoulder = "<joint name=\"shoulder\" type=\"revolute\">";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {with(shoulder, "<joint name=\"shoulder\" type=\"Revolute\">"),
       "arm.urdf:24: <joint name='shoulder'>: attribute 'type' = 'Revolute': not a URDF joint type; allowed: "},
      {with(shoulder, "<joint name=\"shoulder\" type=\"\">"),
       "arm.urdf:24: <joint name='shoulder'>: attribute 'type' = ''"},
      {with(shoulder, "<joint name=\"shoulder\" type=\"fixed \">"),
       "arm.urdf:24: <joint name='shoulder'>: attribute 'type' = 'fixed '"},
      {with("<origin xyz=\"0.3 0 0\"/>", "<origin xyz=\"inf 0 0\"/>"),
       "arm.urdf:33: <origin>: attribute 'xyz' = 'inf 0 0': out of range; allowed: 3 finite numbers, |x| <= 1e6 m"},
      {with("<origin xyz=\"0.3 0 0\"/>", "<origin xyz=\"1e308 0 0\"/>"),
       "arm.urdf:33: <origin>: attribute 'xyz' = '1e308 0 0'"},
      {with("lower=\"-1.5\" upper=\"2.0\"", "lower=\"2.0\" upper=\"-1.5\""),
       "arm.urdf:26: <limit>: attribute 'lower' = '2.0': above upper = '-1.5'"},
      {with("<parent link=\"turret\"/>", "<parent link=\"turet\"/>"),
       "arm.urdf:25: <parent>: attribute 'link' = 'turet': no such link (did you mean 'turret'?)"},
  };
  for (const auto& [urdf, expected] : cases) {
    std::ofstream(dir + "/arm.urdf") << urdf;
    std::ofstream(dir + "/run.yaml") << "model:\n  urdf: arm.urdf\n  body: tool0\nsim:\n  duration: 0.1\n";
    for (const std::string& cmd : {"inspect " + dir + "/arm.urdf", "check " + dir + "/run.yaml",
                                   "run " + dir + "/run.yaml -q --out " + dir + "/out"}) {
      const auto r = runVmsim(cmd);
      EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
      EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
    }
  }
}

// A DH d of 1e308, two DH rows with one joint name and model.offset 1e200 passed check and
// failed the run (exit 1, or MuJoCo's text about the generated MJCF); now check refuses them
// at the user's line (the DH row, not the generated MJCF).
TEST(Cli, BadNumbersAreRefusedByCheckAtTheUsersLine) {
  const std::string dir = cliDir("bad_numbers");
  std::ofstream(dir + "/big_dh.yaml") << "joints:\n  - {name: theta1, a: 1.0}\n  - {name: theta2, a: 0.75, d: 1e308}\n";
  std::ofstream(dir + "/same_dh.yaml") << "joints:\n  - {name: theta1, a: 1.0}\n  - {name: theta1, a: 0.75}\n";
  std::ofstream(dir + "/arm3.urdf") << testing::readFileText(repoPath("mjcf/arm3.urdf"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"model:\n  dh: big_dh.yaml\n",
       "big_dh.yaml:3:32: DH row 2: key 'd': '1e308' is out of range; allowed: a number of magnitude <= 1e6"},
      {"model:\n  dh: same_dh.yaml\n",
       "same_dh.yaml:3: DH row 2: key 'name': joint name 'theta1' is also the name of DH row 1 (line 2)"},
      {"model:\n  urdf: arm3.urdf\n  body: tool0\n  offset: [1e200, 0, 0]\n",
       "c.yaml:4:12: key 'model.offset': value 1e200 is out of range; allowed: >= -1000000 and <= 1000000 [m]"},
  };
  for (const auto& [yaml, expected] : cases) {
    expectCheckRefuses(dir + "/c.yaml", yaml + "target:\n  path: static\n  point: [0.5, 0.2, 0.1]\n", expected);
  }
}

// The model readers print nothing themselves: a rewrite warning printed 2-3 times per command
// and also with -q. (The command reports a run's warnings: at most once, never with -q.)
TEST(Cli, ModelRewriteWarningsArePrintedAtMostOncePerCommand) {
  const std::string dir = cliDir("rewrite_warnings");
  std::ofstream(dir + "/arm.xml")
      << "<mujoco>\n  <option integrator=\"implicitfast\"/>\n  <worldbody>\n"
         "    <body name=\"b\">\n      <joint name=\"j\"/>\n      <geom size=\".1\"/>\n"
         "      <site name=\"ee\" pos=\"0.2 0 0\"/>\n    </body>\n  </worldbody>\n</mujoco>\n";
  std::ofstream(dir + "/run.yaml") << "model:\n  mjcf: arm.xml\nsim:\n  duration: 0.1\ntask:\n  space: position\n"
                                      "target:\n  path: static\n  point: [0.2, 0, 0]\n";
  const std::string warning = "integrator=\"implicitfast\" (MuJoCo >= 3.0) rewritten";
  auto count = [&](const std::string& text) {
    size_t n = 0;
    for (size_t at = text.find(warning); at != std::string::npos; at = text.find(warning, at + 1)) ++n;
    return n;
  };
  const auto check = runVmsim("check " + dir + "/run.yaml");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_LE(count(check.output), 1u) << check.output;
  const auto quiet = runVmsim("run " + dir + "/run.yaml -q --out " + dir + "/out");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(count(quiet.output), 0u) << quiet.output;
  const auto inspect = runVmsim("inspect " + dir + "/arm.xml");
  EXPECT_EQ(count(inspect.output), 1u) << "the report lists it once\n" << inspect.output;
}

// `vmsim run robot.xml`: the config is a model file; the message says so.
TEST(Cli, AModelFileGivenAsTheConfigIsNamedAsOne) {
  const auto r = runVmsim("run " + repoPath("mjcf/panda.xml") + " --out " + cliDir("model_as_config"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("panda.xml:1: key '(top level)': this is a robot model file (MJCF, <mujoco>), not an "
                          "experiment config"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'vmsim inspect "), std::string::npos) << r.output;
}

// inspect MODEL said "chain to site 'flange' (model.site: flange)" while a config without
// model.site failed looking for 'ee': both now name the same default end effector.
TEST(Cli, InspectAndCheckNameTheSameDefaultEndEffector) {
  const std::string dir = cliDir("default_ee");
  for (const auto& [model, ee] :
       std::vector<std::pair<std::string, std::string>>{{"mjcf: " + repoPath("mjcf/panda.xml"), "site 'flange'"},
                                                        {"urdf: " + repoPath("mjcf/arm3.urdf"), "body 'tool0'"}}) {
    std::ofstream(dir + "/c.yaml") << "model:\n  " << model << "\n";
    const auto check = runVmsim("check " + dir + "/c.yaml");
    EXPECT_EQ(check.exit_code, 0) << check.output;
    EXPECT_NE(check.output.find("end effector " + ee + " (default: "), std::string::npos) << check.output;
    const auto inspect = runVmsim("inspect " + model.substr(model.find(' ') + 1));
    EXPECT_NE(inspect.output.find("chain    to " + ee + " (the default: "), std::string::npos) << inspect.output;
  }
}

// model.joints with a typo: the nearest joint is suggested, as for config keys.
TEST(Cli, AMisspeltJointSuggestsTheNearest) {
  const std::string dir = cliDir("joint_typo");
  std::ofstream(dir + "/c.yaml") << "model:\n  mjcf: " << repoPath("mjcf/panda.xml")
                                 << "\n  site: flange\n  joints: [joint1, joint2, jiont3]\n";
  const auto r = runVmsim("check " + dir + "/c.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("c.yaml:4:11: key 'model.joints': joint 'jiont3' not found"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(did you mean 'joint3'?)"), std::string::npos) << r.output;
}

TEST(Cli, InspectModelShowsJointsActuatorsKeyframesAndTheChain) {
  const auto r = runVmsim("inspect " + repoPath("mjcf/panda.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"nq = 9  nv = 9  nu = 8", "joint4  hinge in link4, range [-3.0718, -0.0698]",
                        "actuator1  position on joint 'joint1'", "gripper  other on tendon 'split'",
                        "home  qpos [0 0 0 -1.5708 0 1.5708 0.7854 0.04 0.04]",
                        "joint1, joint2, joint3, joint4, joint5, joint6, joint7",
                        "not controlled (off the chain): finger_joint1, finger_joint2"}) {
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  }
  const auto urdf = runVmsim("inspect " + repoPath("mjcf/arm3.urdf") + " --json");
  ASSERT_EQ(urdf.exit_code, 0) << urdf.output;
  EXPECT_NE(urdf.output.find("\"format\": \"urdf\""), std::string::npos) << urdf.output;
  EXPECT_NE(urdf.output.find("\"end_effector\": \"body 'tool0'\""), std::string::npos) << urdf.output;
}

TEST(Cli, RunPrintsTheControlledJointsKeyframeAndDrive) {
  const std::string dir = cliDir("panda");
  const auto r = runVmsim("run " + repoPath("configs/panda_dynamic.yaml") + " --set sim.duration=0.2 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s :
       {"dofs          joint1, joint2, joint3, joint4, joint5, joint6, joint7  (end effector: site 'tcp')",
        "not controlled finger_joint1, finger_joint2", "initial state keyframe 'home' (model.keyframe)",
        "drive         actuators (low_level.drive: auto)", "drive: actuators not on the controlled joints (gripper)"}) {
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  }
}

// Errors found after parsing (in the model) carry the line of the YAML key that named the
// thing; a default names the key it applies to. Each message has file:line and the key.
TEST(Cli, ErrorsFoundInTheModelNameTheLineOfTheKey) {
  const std::string dir = cliDir("model_lines");
  const std::string planar = repoPath("mjcf/planar2.xml"), uvms = repoPath("mjcf/uvms.xml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"model:\n  mjcf: " + planar + "\n  site: hand\n",
       "lines.yaml:3:9: key 'model.site': site 'hand' not found; sites are: "},
      {"model:\n  mjcf: " + planar + "\n  q0: [0.1, 0.2, 0.3]\n",
       "lines.yaml:3:7: key 'model.q0': 3 values given for 2 controlled joints"},
      {"model:\n  mjcf: " + planar + "\n  joints: [theta1, elbow]\n",
       "lines.yaml:3:11: key 'model.joints': joint 'elbow' not found"},
      {"model:\n  mjcf: " + planar + "\nvehicle:\n  type: floating\n",
       "lines.yaml:4:9: key 'vehicle.type' (with the default vehicle.body: vehicle): body 'vehicle' not found"},
      {"model:\n  mjcf: " + uvms +
           "\n  site: ee\nvehicle:\n  type: floating\n  body: vehicle\n  lock: false\ncontroller:\n  method: wdls\n  "
           "weights: [1, 2]\n",
       "lines.yaml:10:12: key 'controller.weights': "},
      {"- a list\n- not a mapping\n", "lines.yaml:1:1: key '(top level)': the config must be a mapping of sections"},
      {"sim:\n  duration: 1\n",
       "lines.yaml:1:1: key 'model': give exactly one of 'model.mjcf' (an MJCF file), 'model.urdf' (a URDF file) or "
       "'model.dh' (a DH table); the config has no 'model' section"},
      {"model:\n  mjcf: " + planar + "\n  dh: [{a: 1}]\n",
       "lines.yaml:3:7: key 'model': give exactly one of 'model.mjcf' (an MJCF file), 'model.urdf' (a URDF file) or "
       "'model.dh' (a DH table); more than one is given"},
  };
  for (const auto& [yaml, expected] : cases) expectCheckRefuses(dir + "/lines.yaml", yaml, expected);
}

// A DH table file's problems name the table's file and line, and the config key that named it.
TEST(Cli, DhTableFileErrorsNameTheTableLine) {
  const std::string dir = cliDir("dh_lines");
  const std::string cfg = dir + "/arm.yaml";
  std::ofstream(cfg) << "model:\n  dh: table.yaml\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"rows:\n  - {a: 1}\n",
       "table.yaml:1:1: key 'joints': a DH table file is a mapping with a 'joints:' list of rows (the DH table of " +
           cfg + ":2:7: key 'model.dh')"},
      {"joints:\n  - {a: 1, d: 0x2}\n", "table.yaml:2:15: DH row 1: key 'd': '0x2' is not a finite number (m or rad)"},
      {"joints:\n  - {a: 1, type: [x]}\n", "table.yaml:2:18: DH row 1: key 'type': expected revolute or prismatic"},
      {"joints: {a: 1\n", "YAML syntax error"},
      {"joints: []\n", "table.yaml:1:9: key 'joints': a DH table must be a non-empty list of rows"},
  };
  for (const auto& [table, expected] : cases) {
    std::ofstream(dir + "/table.yaml") << table;
    const auto r = runVmsim("check " + cfg);
    EXPECT_EQ(r.exit_code, 2) << table << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
  }
}

// A key given twice (a section, a key of a section, a key of a task) is validated in every copy
// by yaml-cpp's tree but looked up as the first: the run silently used the first copy. Every
// YAML input (config, --set value, sweep file, DH table file) refuses it naming both lines.
TEST(Cli, AKeyGivenTwiceIsBadInputNamingBothLines) {
  const std::string dir = cliDir("twice");
  const std::string model = "model:\n  mjcf: " + repoPath("mjcf/planar2.xml") + "\n";
  const std::vector<std::pair<std::string, std::string>> configs = {
      {model + "controller:\n  gain: 2\ncontroller:\n  gain: 5\n",
       "twice.yaml:5:1: key 'controller': given twice, at lines 3 and 5; a key may appear once in a mapping"},
      {model + "controller:\n  gain: 2\n  method: pinv\n  gain: 5\n",
       "twice.yaml:6:3: key 'controller.gain': given twice, at lines 4 and 6"},
      {model + "tasks:\n  - type: posture\n    gain: 1\n    gain: 3\n  - type: ee\n",
       "twice.yaml:6:5: key 'tasks[0].gain': given twice, at lines 5 and 6"},
  };
  for (const auto& [yaml, expected] : configs) expectCheckRefuses(dir + "/twice.yaml", yaml, expected);
  std::ofstream(dir + "/once.yaml") << model;
  const auto set = runVmsim("check " + dir + "/once.yaml --set 'controller={gain: 1, gain: 5}'");
  EXPECT_EQ(set.exit_code, 2) << set.output;
  EXPECT_NE(set.output.find("--set controller={gain: 1, gain: 5}: key 'controller.gain': given twice"),
            std::string::npos)
      << set.output;
  std::ofstream(dir + "/sweep.yaml") << "base: " << repoPath("configs/planar2_tracking.yaml")
                                     << "\nset:\n  sim.duration: 0.1\ngrid:\n  controller.gain: [1, 2]\n"
                                        "set:\n  sim.duration: 0.2\n";
  const auto sweep = runVmsim("sweep " + dir + "/sweep.yaml --no-plot -q --out " + dir + "/sweep_out");
  EXPECT_EQ(sweep.exit_code, 2) << sweep.output;
  EXPECT_NE(sweep.output.find("sweep.yaml:6:1: key 'set': given twice, at lines 2 and 6"), std::string::npos)
      << sweep.output;
  std::ofstream(dir + "/arm.yaml") << "model:\n  dh: table.yaml\n";
  std::ofstream(dir + "/table.yaml") << "joints:\n  - {type: revolute, d: 0.1, a: 0.5, d: 0.2}\n";
  const auto dh = runVmsim("check " + dir + "/arm.yaml");
  EXPECT_EQ(dh.exit_code, 2) << dh.output;
  EXPECT_NE(dh.output.find("table.yaml:2:38: key 'joints[0].d': given twice, at columns 22 and 38 of line 2"),
            std::string::npos)
      << dh.output;
}

// yaml-cpp's message for a tab in the indentation ("illegal map value") does not say "tab".
TEST(Cli, ATabInTheIndentationIsNamed) {
  const std::string dir = cliDir("tab");
  std::ofstream(dir + "/tab.yaml") << "model:\n  mjcf: " << repoPath("mjcf/planar2.xml") << "\nsim:\n\tduration: 1\n";
  const auto r = runVmsim("check " + dir + "/tab.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir + "/tab.yaml:4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 4 indents with a tab; YAML indents with spaces only"), std::string::npos) << r.output;
}

// A rule about a key the file leaves out (or gives) names the line of the key that asks for it,
// not the document's first line.
TEST(Cli, ARuleAboutAKeyNamesTheLineOfTheKeyThatAsks) {
  const std::string dir = cliDir("asking_key");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"model:\n  mjcf: " + repoPath("mjcf/wheeled_arm.xml") +
           "\n  site: ee\nvehicle:\n  type: wheeled\n"
           "  body: chassis\n",
       "ask.yaml:5:9: key 'vehicle.type' (with the default vehicle.wheel_joints: []): vehicle.type 'wheeled' needs "
       "exactly 2 wheel joints"},
      {"model:\n  mjcf: " + repoPath("mjcf/planar2.xml") +
           "\ntask:\n  space: planar\ncontroller:\n"
           "  method: inverse\ntasks:\n  - type: ee\n  - type: posture\n",
       "ask.yaml:6:11: key 'controller.method': 'inverse' solves square Jacobians only"},
  };
  for (const auto& [yaml, expected] : cases) expectCheckRefuses(dir + "/ask.yaml", yaml, expected);
}

// A task's numbers are bounded: a posture q of 1e308 wrote inf into the log and exited 0.
TEST(Cli, TaskNumbersOutsideTheirBoundsAreBadInput) {
  const std::string dir = cliDir("task_bounds");
  const std::string head = "model:\n  mjcf: " + repoPath("mjcf/planar2.xml") + "\nsim:\n  duration: 0.1\ntasks:\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  - type: ee\n  - type: posture\n    q: [0, 1e308]\n",
       "bounds.yaml:8:12: key 'tasks[1].q': '1e308' is out of range; allowed: >= -1e+06 and <= 1e+06 [rad | m]"},
      {"  - type: ee\n  - type: posture\n    gain: 1e300\n",
       "bounds.yaml:8:11: key 'tasks[1].gain': '1e300' is out of range; allowed: > 0 and <= 1e+06 [1/s]"},
      {"  - {type: joint_limits, margin: 1e9}\n  - type: ee\n",
       "bounds.yaml:6:34: key 'tasks[0].margin': '1e9' is out of range; allowed: > 0 and <= 1e+06 [rad | m]"},
  };
  for (const auto& [tasks, expected] : cases) {
    std::ofstream(dir + "/bounds.yaml") << head + tasks;
    const auto r = runVmsim("run " + dir + "/bounds.yaml -q --out " + dir + "/out");
    EXPECT_EQ(r.exit_code, 2) << tasks << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
  }
}

// A huge value (a 1 MB keyframe name) is cut in the error line, not echoed whole.
TEST(Cli, AHugeValueIsCutInTheErrorLine) {
  const std::string dir = cliDir("huge_value");
  std::ofstream(dir + "/huge.yaml") << "model:\n  mjcf: " << repoPath("mjcf/panda.xml") << "\n  site: tcp\n"
                                    << "  keyframe: " << std::string(1 << 20, 'k') << "\n";
  const auto r = runVmsim("check " + dir + "/huge.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 300);
  EXPECT_NE(r.output.find("key 'model.keyframe'"), std::string::npos) << r.output.substr(0, 300);
  EXPECT_NE(r.output.find("(1048576 characters)"), std::string::npos) << r.output.substr(0, 300);
  EXPECT_LT(r.output.size(), 2000u) << r.output.substr(0, 300);
}

// A Ctrl-C in the first milliseconds, while the shared libraries run their constructors (before
// main; tens of milliseconds with LLVM under OSMesa), killed vmsim by the default action. The
// probe library, preloaded, raises SIGINT from its constructor, as such a Ctrl-C would.
TEST(Cli, ASignalWhileTheLibrariesStartExits130) {
  const std::string dir = cliDir("library_signal");
  ASSERT_EQ(setenv("LD_PRELOAD", VMSIM_STARTUP_SIGNAL_PROBE, 1), 0);
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_before = asan ? asan : "";
  setenv("ASAN_OPTIONS", (asan_before + (asan_before.empty() ? "" : ":") + "verify_asan_link_order=0").c_str(), 1);
  const pid_t pid = testing::spawnVmsim({"check", repoPath("configs/default.yaml")}, dir + "/stderr.txt");
  unsetenv("LD_PRELOAD");
  if (asan)
    setenv("ASAN_OPTIONS", asan_before.c_str(), 1);
  else
    unsetenv("ASAN_OPTIONS");
  ASSERT_GT(pid, 0);
  const testing::Ending e = testing::waitVmsim(pid, 30);
  EXPECT_EQ(e.signal, 0) << "killed by signal " << e.signal;
  EXPECT_EQ(e.exit_code, 130) << testing::readFileText(dir + "/stderr.txt");
}

// The libraries loaded before main are what vmsim needs for every command: OSMesa (and with it
// LLVM, Z3, ICU) is loaded only by a command that renders. Linked, it took the dynamic loader
// tens of milliseconds before any handler could be installed, and every command that much
// longer to start. `check` is held at its first output line (a full pipe) while its mappings
// are read.
TEST(Cli, ACommandThatDoesNotRenderDoesNotLoadOsmesa) {
  const std::string dir = cliDir("no_osmesa");
  int fds[2];
  ASSERT_EQ(pipe2(fds, O_NONBLOCK | O_CLOEXEC), 0);
  const std::string fill(4096, 'x');
  while (::write(fds[1], fill.data(), fill.size()) > 0) {
  }
  ASSERT_EQ(fcntl(fds[1], F_SETFL, 0), 0);  // blocking again: vmsim's first write blocks
  const pid_t pid = testing::spawnVmsim({"check", repoPath("configs/default.yaml")}, dir + "/stderr.txt", fds[1]);
  ASSERT_GT(pid, 0);
  std::string maps;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (maps.find("libmujoco") == std::string::npos && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    maps = testing::readFileText("/proc/" + std::to_string(pid) + "/maps");
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // well into the command
  maps = testing::readFileText("/proc/" + std::to_string(pid) + "/maps");
  kill(pid, SIGKILL);
  testing::waitVmsim(pid, 30);
  close(fds[0]);
  close(fds[1]);
  EXPECT_NE(maps.find("libmujoco"), std::string::npos) << maps;
  EXPECT_EQ(maps.find("libOSMesa"), std::string::npos) << "OSMesa is loaded by `vmsim check`";
  EXPECT_EQ(maps.find("libLLVM"), std::string::npos) << "LLVM is loaded by `vmsim check`";
}

}  // namespace
}  // namespace vmsim
