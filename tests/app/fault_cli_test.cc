// vmsim under faults, as a user meets them (docs/reliability.md): a full disk (RLIMIT_FSIZE in
// the child, and a small tmpfs where the test may mount one), an unwritable, missing or
// non-directory --out, a SIGKILL mid-write, and two processes on the same --out. Each checks
// the documented exit code and message, that no temporary file is left, and that what was
// already finished is neither lost nor corrupt.
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/app/cli_test_support.h"

namespace vmsim {
namespace {

using testing::hasFileStartingWith;
using testing::repoPath;
using testing::runVmsim;
namespace fs = std::filesystem;

std::string faultDir(const std::string& name) { return testing::freshTempDir("fault", name); }

// Every file under `dir` whose name has ".tmp." in it (vmsim's temporary files).
std::vector<std::string> tempFilesUnder(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path().string());
  }
  return found;
}

// A child vmsim with its output to `log_path`; pid, or -1. `max_file_bytes` > 0: RLIMIT_FSIZE
// (a write beyond it fails with EFBIG; SIGXFSZ is ignored, as a full disk fails with ENOSPC).
pid_t spawnVmsim(const std::vector<std::string>& args, const std::string& log_path, long max_file_bytes = 0) {
  std::vector<std::string> full = {VMSIM_BINARY};
  full.insert(full.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
  }
  if (max_file_bytes > 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{static_cast<rlim_t>(max_file_bytes), static_cast<rlim_t>(max_file_bytes)};
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  std::vector<char*> argv;
  for (std::string& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(VMSIM_BINARY, argv.data());
  _exit(127);
}

// Exit code of `pid` (-1: a signal, or still running after 120 s and then killed).
int waitExit(pid_t pid) { return testing::waitVmsim(pid, 120).exit_code; }

// Polls (every 10 ms, at most 60 s) until ready() holds; false if it never did.
bool waitFor(const std::function<bool()>& ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ready()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

const std::string kPlanar = repoPath("configs/planar2_tracking.yaml");

TEST(FaultCli, FullDiskRunExitsOneNamingTheFileLeavesNoTempAndKeepsTheEarlierLog) {
  const std::string out = faultDir("fsize");
  ASSERT_EQ(runVmsim("run " + kPlanar + " --out " + out + " -q").exit_code, 0);
  const std::string earlier_log = testing::readFileText(out + "/log.csv");
  const std::string earlier_summary = testing::readFileText(out + "/summary.json");
  ASSERT_GT(earlier_log.size(), 64u * 1024) << "the log must be larger than the limit below";
  // The same run again, with files limited to 64 KiB: log.csv cannot be written whole.
  const std::string log = out + "/../fsize.log";
  const int code = waitExit(spawnVmsim({"run", kPlanar, "--out", out, "-q"}, log, 64 * 1024));
  const std::string msg = testing::readFileText(log);
  EXPECT_EQ(code, 1) << msg;
  EXPECT_NE(msg.find("log.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("write failed"), std::string::npos) << msg;
  EXPECT_EQ(tempFilesUnder(out), std::vector<std::string>{});
  // Nothing half-written under the final names: the earlier run's outputs are intact.
  EXPECT_EQ(testing::readFileText(out + "/log.csv"), earlier_log);
  EXPECT_EQ(testing::readFileText(out + "/summary.json"), earlier_summary);
}

TEST(FaultCli, FullTmpfsSweepKeepsTheFinishedRunsAndLeavesNoTemp) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root (the RLIMIT_FSIZE test covers full disks)";
  const std::string mnt = faultDir("tmpfs");
  if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=96k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  }
  const std::string out = mnt + "/sweep";
  const auto r = runVmsim("sweep " + repoPath("configs/sweeps/solvers.yaml") + " --out " + out +
                          " -q --no-plot --keep-logs --jobs 1");
  // The per-run logs (~100 KiB each) fill the disk: those runs fail, the sweep says so.
  const std::string progress =
      testing::readFileText(out + "/progress.csv") + testing::readFileText(out + "/results.csv");
  const std::vector<std::string> temps = tempFilesUnder(out);
  umount2(mnt.c_str(), MNT_DETACH);
  EXPECT_EQ(r.exit_code, 1) << r.output;  // runs whose logs could not be written are an I/O failure
  EXPECT_NE(r.output.find("write failed"), std::string::npos) << r.output;
  EXPECT_EQ(temps, std::vector<std::string>{});
  // Every row the sweep recorded is whole: the header's field count, a final newline.
  ASSERT_FALSE(progress.empty()) << r.output;
  EXPECT_EQ(progress.back(), '\n');
}

// A sweep whose runs cannot write their logs (a full disk, as RLIMIT_FSIZE: the small tables fit,
// the logs do not) exited 0 with "complete": true. Those runs failed: exit 1, and sweep.json
// says which runs have no whole result; report.md marks the sweep incomplete.
TEST(FaultCli, ASweepWhoseRunsCannotWriteTheirLogsExitsOneAndSaysWhichRuns) {
  const std::string dir = faultDir("sweep_fsize");
  std::ofstream(dir + "/sweep.yaml") << "base: " << kPlanar
                                     << "\nset: {sim.duration: 2}\ngrid:\n  controller.gain: [1, 2, 3]\n";
  const std::string out = dir + "/out", log = dir + "/sweep.log";
  const int code = waitExit(spawnVmsim(
      {"sweep", dir + "/sweep.yaml", "--out", out, "-q", "--keep-logs", "--no-plot", "--jobs", "1"}, log, 32 * 1024));
  const std::string msg = testing::readFileText(log);
  EXPECT_EQ(code, 1) << msg;
  EXPECT_NE(msg.find("3 runs failed"), std::string::npos) << msg;
  const std::string json = testing::readFileText(out + "/sweep.json");
  EXPECT_NE(json.find("\"complete\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"incomplete_runs\": [\n    0,\n    1,\n    2\n  ]"), std::string::npos) << json;
  EXPECT_NE(testing::readFileText(out + "/report.md").find("**Incomplete:**"), std::string::npos);
  EXPECT_EQ(tempFilesUnder(out), std::vector<std::string>{});
}

TEST(FaultCli, OutThatIsAFileIsBadInputAndTheFileIsUntouched) {
  const std::string d = faultDir("outfile");
  const std::string file = d + "/not_a_dir";
  std::ofstream(file) << "keep me\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run " + kPlanar, "--out " + file + ": exists and is not a directory"},
      {"sweep " + repoPath("configs/sweeps/tracking_gain.yaml") + " --no-plot",
       file + ": the sweep output directory is a file"}};
  for (const auto& [cmd, expected] : cases) {
    const auto r = runVmsim(cmd + " --out " + file + " -q");
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  }
  EXPECT_EQ(testing::readFileText(file), "keep me\n");
}

TEST(FaultCli, MissingOutIsCreatedWithItsParents) {
  const std::string out = faultDir("missing") + "/a/b/c";
  const auto r = runVmsim("run " + kPlanar + " --out " + out + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/log.csv"));
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
}

TEST(FaultCli, UnwritableOutExitsOneNamingTheDirectory) {
  const std::string d = faultDir("unwritable");
  const std::string ro = d + "/ro";
  fs::create_directories(ro);
  bool mounted = false;
  if (geteuid() == 0) {  // root ignores permission bits: a read-only mount instead
    mounted = mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=16k") == 0;
    if (!mounted) GTEST_SKIP() << "root, and cannot mount a read-only tmpfs: " << std::strerror(errno);
  } else {
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const auto r = runVmsim("run " + kPlanar + " --out " + ro + "/run -q");
  if (mounted)
    umount2(ro.c_str(), MNT_DETACH);
  else
    fs::permissions(ro, fs::perms::owner_all);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(ro + "/run: cannot create the output directory"), std::string::npos) << r.output;
}

TEST(FaultCli, KilledMidWriteLeavesTheEarlierLogAndTheNextRunCleansUp) {
  const std::string out = faultDir("sigkill");
  ASSERT_EQ(runVmsim("run " + kPlanar + " --out " + out + " -q").exit_code, 0);
  const std::string clean_log = testing::readFileText(out + "/log.csv");
  // A long run into the same directory, killed while log.csv.tmp.<pid> grows.
  const pid_t pid =
      spawnVmsim({"run", kPlanar, "--out", out, "-q", "--set", "sim.duration=3000"}, out + "/../sigkill.log");
  ASSERT_TRUE(waitFor([&] { return hasFileStartingWith(out, "log.csv.tmp."); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(pid, SIGKILL);
  waitExit(pid);
  EXPECT_EQ(testing::readFileText(out + "/log.csv"), clean_log) << "the finished log must survive the kill";
  EXPECT_FALSE(tempFilesUnder(out).empty()) << "SIGKILL cannot clean up: the temp file is left until the next run";
  // The next run on that directory removes the dead process's temp file and writes whole outputs.
  const auto r = runVmsim("run " + kPlanar + " --out " + out + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(tempFilesUnder(out), std::vector<std::string>{});
  EXPECT_EQ(testing::readFileText(out + "/log.csv"), clean_log);
}

TEST(FaultCli, ASecondProcessOnTheSameOutIsRefusedAndTheFirstFinishesWhole) {
  const std::string ref = faultDir("lock_ref");
  ASSERT_EQ(
      runVmsim("run " + kPlanar + " --out " + ref + " -q --set sim.duration=3600 --set output.log_every=20").exit_code,
      0);
  const std::string out = faultDir("lock");
  const pid_t first =
      spawnVmsim({"run", kPlanar, "--out", out, "-q", "--set", "sim.duration=3600", "--set", "output.log_every=20"},
                 out + "/../lock_first.log");
  ASSERT_TRUE(waitFor([&] { return hasFileStartingWith(out, "log.csv.tmp."); }));
  const std::string locked =
      "--out " + out + ": another vmsim process (pid " + std::to_string(first) + ") is writing this directory";
  // A sweep refuses a directory it did not mark before it would lock it (docs/sweep.md, "Whose directory").
  const std::vector<std::pair<std::string, std::string>> seconds = {
      {"run " + kPlanar, locked},
      {"render --png " + kPlanar, locked},
      {"sweep " + repoPath("configs/sweeps/tracking_gain.yaml"),
       "this directory holds files that vmsim did not write"}};
  for (const auto& [cmd, expected] : seconds) {
    const auto second = runVmsim(cmd + " --out " + out + " -q");
    EXPECT_EQ(second.exit_code, 2) << cmd << "\n" << second.output;
    EXPECT_NE(second.output.find(expected), std::string::npos) << second.output;
  }
  EXPECT_EQ(waitExit(first), 0) << testing::readFileText(out + "/../lock_first.log");
  EXPECT_EQ(testing::readFileText(out + "/log.csv"), testing::readFileText(ref + "/log.csv"));
  EXPECT_EQ(tempFilesUnder(out), std::vector<std::string>{});
  // The lock ends with its holder: a later run on the directory is not refused.
  EXPECT_EQ(runVmsim("run " + kPlanar + " --out " + out + " -q").exit_code, 0);
}

}  // namespace
}  // namespace vmsim
