// `vmsim sweep` and `vmsim merge` as a user runs them: outputs, exit codes, GNU parallel
// shards merged byte-for-byte into the full sweep, and Ctrl-C (SIGINT) keeping finished runs.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include "render/subprocess.h"
#include "sweep/sweep_results.h"
#include "tests/app/cli_test_support.h"
#include "tests/required_tools.h"
#include "tests/sweep/sweep_test_support.h"

namespace vmsim {
namespace {

namespace fs = std::filesystem;
using testing::readText;
using testing::TempDir;
using testing::writeSweep;

using Ran = testing::CommandResult;
Ran shell(const std::string& cmd) { return testing::runShell(cmd); }
Ran vmsim(const std::string& args) { return testing::runVmsim(args); }

const char* kGrid =
    "set: {sim.duration: 1}\n"
    "grid:\n"
    "  controller.feedforward: [true, false]\n"
    "  controller.gain: [1, 4, 10]\n";

TEST(SweepCli, WritesResultsReportAndOverlayPlot) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  TempDir dir;
  const std::string sweep = writeSweep(dir, "grid.yaml", kGrid);
  const Ran r = vmsim("sweep " + sweep + " --jobs 2 --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("6 of 6 runs on 2 threads"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("best: run 2 (feedforward=true, gain=10)"), std::string::npos) << r.output;
  const SweepTable t = readSweepCsv(dir / "out/results.csv");
  EXPECT_EQ(t.rows.size(), 6u);
  EXPECT_NE(readText(dir / "out/report.md").find("| **1 (best)** | 2 | **feedforward=true, gain=10** |"),
            std::string::npos);
  const std::string png = readText(dir / "out/error_norm.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(dir / "out/runs"));  // logs only kept on request
  EXPECT_TRUE(fs::exists(dir / "out/timing.csv"));
}

// A stack sweep (more than one level) gets the tasks overlay and its link; a one-task sweep neither.
TEST(SweepCli, TasksOverlayOnlyForAStackSweep) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  TempDir dir;
  const std::string stack =
      writeSweep(dir, "stack.yaml",
                 "set: {sim.duration: 0.3}\n"
                 "runs:\n"
                 "  - {label: ee only, set: {tasks: [{type: ee}]}}\n"
                 "  - {label: ee > attitude, set: {tasks: [{type: ee}, {type: vehicle_attitude}]}}\n"
                 "rank_by: task_vehicle_attitude_final_error\n",
                 "uvms_task_priority.yaml");
  const Ran r = vmsim("sweep " + stack + " --out " + (dir / "stack"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tasks.png/.pdf"), std::string::npos) << r.output;
  const std::string png = readText(dir / "stack/tasks.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_TRUE(fs::exists(dir / "stack/tasks.pdf"));
  EXPECT_NE(readText(dir / "stack/report.md").find("(tasks.png)"), std::string::npos);
  const std::string one = writeSweep(dir, "one.yaml", "set: {sim.duration: 0.3}\ngrid:\n  controller.gain: [1, 2]\n");
  ASSERT_EQ(vmsim("sweep " + one + " -q --out " + (dir / "one")).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "one/error_norm.png"));
  EXPECT_FALSE(fs::exists(dir / "one/tasks.png"));
  EXPECT_EQ(readText(dir / "one/report.md").find("tasks.png"), std::string::npos);
}

// rank_by a name that is not a metric of this sweep: exit 2 before any run, naming the file,
// line, column, key and value, and listing the sweep's own metrics.
TEST(SweepCli, AnUnknownRankByIsExit2ListingTheSweepsMetrics) {
  TempDir dir;
  const std::string sweep =
      writeSweep(dir, "rank.yaml", "set: {sim.duration: 0.3}\nrank_by: peak_thrust\n", "rov8_task_priority.yaml");
  const Ran r = vmsim("sweep " + sweep + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rank.yaml:3:10: key 'rank_by': 'peak_thrust' is not a metric of this sweep (did you mean "
                          "'peak_thrust_N'?); its metrics are: rms_position_error_m,"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("task_joint_limits_rms_error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SweepCli, Jobs1AndJobs2AreByteIdentical) {
  TempDir dir;
  const std::string sweep = writeSweep(dir, "grid.yaml", kGrid);
  ASSERT_EQ(vmsim("sweep " + sweep + " -q --no-plot --jobs 1 --out " + (dir / "j1")).exit_code, 0);
  ASSERT_EQ(vmsim("sweep " + sweep + " -q --no-plot --jobs 2 --out " + (dir / "j2")).exit_code, 0);
  EXPECT_EQ(readText(dir / "j1/results.csv"), readText(dir / "j2/results.csv"));
  EXPECT_EQ(readText(dir / "j1/report.md"), readText(dir / "j2/report.md"));
}

TEST(SweepCli, ABadSweepIsExit2BeforeAnythingRuns) {
  TempDir dir;
  const std::string sweep = writeSweep(dir, "bad.yaml", "grid:\n  controller.method: [inverse, dsl]\n");
  const Ran r = vmsim("sweep " + sweep + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:3:32: run 1 (method=dsl): key 'controller.method'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'dls'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(vmsim("sweep " + sweep + " --shard 2/2").exit_code, 2);
  const Ran not_a_sweep = vmsim("merge " + dir.path());  // a directory without sweep outputs
  EXPECT_EQ(not_a_sweep.exit_code, 2) << not_a_sweep.output;
  EXPECT_NE(not_a_sweep.output.find("no sweep.json"), std::string::npos) << not_a_sweep.output;
}

TEST(SweepCli, GnuParallelShardsMergeIntoTheFullSweep) {
  if (render::findExecutable("parallel").empty())
    GTEST_SKIP() << "GNU parallel is not installed (Debian package 'parallel')";
  TempDir dir;
  const std::string sweep = writeSweep(dir, "grid.yaml", kGrid);
  const Ran full = vmsim("sweep " + sweep + " -q --jobs 2 --out " + (dir / "full"));
  ASSERT_EQ(full.exit_code, 0) << full.output;
  // One process per shard, as on several hosts (--sshlogin) or a cluster; here 3 local jobs.
  const Ran shards =
      shell("cd " + dir.path() + " && HOME=" + dir.path() + " parallel --will-cite --halt now,fail=1 -j 3 " +
            VMSIM_BINARY + " sweep " + sweep + " -q --jobs 1 --keep-logs --shard {}/3 --out shard{} ::: 0 1 2");
  ASSERT_EQ(shards.exit_code, 0) << shards.output;
  const Ran merged = vmsim("merge " + (dir / "shard0") + " " + (dir / "shard1") + " " + (dir / "shard2") + " --out " +
                           (dir / "merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("6 of 6 runs from 3 directories"), std::string::npos) << merged.output;
  for (const char* f : {"results.csv", "report.md", "sweep.json"}) {
    EXPECT_EQ(readText(dir / (std::string("merged/") + f)), readText(dir / (std::string("full/") + f))) << f;
  }
  EXPECT_GT(readText(dir / "merged/error_norm.png").size(), 1000u);     // from the shards' kept logs
  EXPECT_EQ(readSweepCsv(dir / "shard1/results.csv").rows.size(), 2u);  // runs 1 and 4

  // A missing shard: merged what there is, exit 1, the missing runs named.
  const Ran partial =
      vmsim("merge " + (dir / "shard0") + " " + (dir / "shard2") + " --no-plot --out " + (dir / "partial"));
  EXPECT_EQ(partial.exit_code, 1) << partial.output;
  EXPECT_NE(partial.output.find("2 runs missing: 1 4"), std::string::npos) << partial.output;
}

TEST(SweepCli, SigintStopsCleanlyAndKeepsFinishedRuns) {
  TempDir dir;
  // Run 0 takes well under a second, run 1 minutes, run 2 never starts (--jobs 1).
  const std::string sweep = writeSweep(dir, "long.yaml",
                                       "set: {sim.duration: 3000, sim.control_every: 1, output.log_every: 1000}\n"
                                       "runs:\n"
                                       "  - {label: short, set: {sim.duration: 0.5}}\n"
                                       "  - {label: long, set: {controller.gain: 2}}\n"
                                       "  - {label: never, set: {controller.gain: 3}}\n");
  const std::string out = dir / "out";
  const std::string log = dir / "stderr.txt";
  // Ctrl-C once run 0 has finished (its summary.json appears) and run 1 is under way.
  const std::string done0 = out + "/runs/0000/summary.json";
  const int code = testing::interruptVmsim({"sweep", sweep, "--jobs", "1", "--keep-logs", "--no-plot", "--out", out},
                                           log, [&] { return fs::exists(done0); });
  ASSERT_NE(code, -1) << "vmsim sweep did not finish run 0 or did not stop after SIGINT\n" << readText(log);
  EXPECT_EQ(code, 130) << readText(log);
  EXPECT_NE(readText(log).find("cancelled: 2 of 3 runs recorded"), std::string::npos) << readText(log);

  const SweepTable t = readSweepCsv(out + "/results.csv");  // well-formed
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(0, "status"), "ok");
  EXPECT_EQ(t.text(1, "status"), "cancelled");
  EXPECT_LT(t.number(1, "sim_time_s"), 3000.0);
  EXPECT_FALSE(readSweepInfo(out + "/sweep.json").complete);
  EXPECT_FALSE(fs::exists(out + "/runs/0002"));
}

// A signal after the last run finished (while the sweep draws its figures) printed
// "interrupted" and exited 0: it is exit 130, with outputs that are whole and complete.
TEST(SweepCli, ASignalAfterTheRunsFinishedExits130WithWholeOutputs) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  TempDir dir;
  const std::string sweep =
      writeSweep(dir, "grid.yaml", "set: {sim.duration: 0.5}\ngrid:\n  controller.gain: [1, 2, 3, 4]\n");
  const std::string log = dir / "stderr.txt";
  for (int attempt = 0; attempt < 5; ++attempt) {
    const std::string out = dir / ("out" + std::to_string(attempt));
    const pid_t pid = testing::spawnVmsim({"sweep", sweep, "--jobs", "1", "--out", out, "-q"}, log);
    ASSERT_GT(pid, 0);
    // results.csv appears once every run has finished, just before the figures are drawn.
    siginfo_t info{};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(out + "/results.csv") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    info.si_pid = 0;
    waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
    if (info.si_pid == pid) {  // it ended before the signal: again
      testing::waitVmsim(pid, 10);
      continue;
    }
    kill(pid, SIGINT);
    const testing::Ending e = testing::waitVmsim(pid, 120);
    EXPECT_EQ(e.exit_code, 130) << readText(log);
    EXPECT_NE(readText(log).find("interrupted after its runs had finished; the outputs are whole"), std::string::npos)
        << readText(log);
    EXPECT_TRUE(readSweepInfo(out + "/sweep.json").complete);
    EXPECT_EQ(readSweepCsv(out + "/results.csv").rows.size(), 4u);
    return;
  }
  FAIL() << "the sweep ended before every signal";
}

// The shipped seeds' comparison (configs/sweeps/tracking_gain.yaml): a circle of radius
// r = 0.3 m at w = 2 pi / 5 rad/s. Without feedforward the error obeys e' = sigma_d' - K e, whose
// steady state on a circle has |e| = r w / sqrt(K^2 + w^2) (0.2347 m at K = 1, 0.0374 m at
// K = 10; the transient e^(-K t) is gone after 10 s). With feedforward the rms error falls as
// K rises.
TEST(SweepCli, ShippedGainSweepMatchesTheFirstOrderLag) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  TempDir dir;
  const Ran r = vmsim("sweep " + testing::repoPath("configs/sweeps/tracking_gain.yaml") + " -q --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const SweepTable t = readSweepCsv(dir / "out/results.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  const double rr = 0.3, w = 2 * M_PI / 5;
  double rms_ff[2] = {0, 0};
  for (size_t i = 0; i < t.rows.size(); ++i) {
    ASSERT_EQ(t.text(i, "status"), "ok");
    const double K = t.number(i, "controller.gain");
    if (t.text(i, "controller.feedforward") == "false") {
      const double lag = rr * w / std::sqrt(K * K + w * w);
      EXPECT_NEAR(t.number(i, "final_position_error_m"), lag, 0.01 * lag) << "K = " << K;
    } else {
      rms_ff[K > 5 ? 1 : 0] = t.number(i, "rms_position_error_m");
    }
  }
  EXPECT_LT(rms_ff[1], 0.5 * rms_ff[0]);
  EXPECT_TRUE(fs::exists(dir / "out/error_norm.png"));
}

// The shipped solver comparison (configs/sweeps/solvers.yaml), planar arm a1 = 1, a2 = 0.75.
// Inside the workspace every solver reaches the target. Outside it (|p| = 2.309 m, reach
// 1.75 m) none can: the error ends at least at the gap 0.559 m, and DLS with lambda >= 0.1
// ends at the closest reachable point (the gap, to 1 mm), with every joint speed below the
// DLS bound |x_dot| / (2 lambda) = K e0 / (2 lambda) (e0 = 1.119 m, K = 2 1/s).
TEST(SweepCli, ShippedSolverSweepShowsTheSingularityBehaviour) {
  TempDir dir;
  const Ran r =
      vmsim("sweep " + testing::repoPath("configs/sweeps/solvers.yaml") + " -q --no-plot --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const SweepTable t = readSweepCsv(dir / "out/results.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  const double gap = std::hypot(2.2, 0.7) - 1.75, e0 = 1.119, K = 2;
  int inside = 0, outside = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.text(i, "label"));
    ASSERT_EQ(t.text(i, "status"), "ok");
    const double final_error = t.number(i, "final_position_error_m");
    const bool is_outside = t.text(i, "target.point").find("2.2") != std::string::npos;
    const std::string method = t.text(i, "controller.method");
    if (!is_outside) {
      ++inside;
      EXPECT_LT(final_error, 1e-3);
      continue;
    }
    ++outside;
    EXPECT_GT(final_error, gap - 1e-3);
    if (method == "dls") {
      const double lambda = t.number(i, "controller.damping");
      EXPECT_LE(t.number(i, "peak_speed"), K * e0 / (2 * lambda));
      if (lambda >= 0.1) {
        EXPECT_NEAR(final_error, gap, 1e-3);
      }
    }
  }
  EXPECT_EQ(inside, 6);
  EXPECT_EQ(outside, 6);
}

// Every sweep in configs/sweeps/ runs to the end with every run ok (the two seeds' sweeps are
// checked against theory above).
TEST(SweepCli, EveryShippedSweepRunsWithEveryRunOk) {
  std::vector<fs::path> sweeps;
  for (const auto& e : fs::directory_iterator(testing::repoPath("configs/sweeps"))) {
    if (e.path().extension() == ".yaml") sweeps.push_back(e.path());
  }
  std::sort(sweeps.begin(), sweeps.end());
  ASSERT_GE(sweeps.size(), 3u);
  for (const fs::path& p : sweeps) {
    SCOPED_TRACE(p.string());
    TempDir dir;
    const Ran r = vmsim("sweep " + p.string() + " -q --no-plot --out " + (dir / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const SweepTable t = readSweepCsv(dir / "out/results.csv");
    ASSERT_FALSE(t.rows.empty());
    for (size_t i = 0; i < t.rows.size(); ++i) EXPECT_EQ(t.text(i, "status"), "ok") << t.text(i, "label");
  }
}

// The audit's reproduction: a sweep whose name climbs out of out/sweeps/ used to remove
// victim/runs. Now the name is refused at its line (exit 2) and nothing is touched; and a
// --out of someone else's files is refused too.
TEST(SweepCli, ASweepNameOrOutDirectoryNeverDeletesFilesVmsimDidNotWrite) {
  TempDir dir;
  fs::create_directories(dir / "victim/runs/keep");
  testing::writeText(dir / "victim/runs/keep/data.txt", "precious");
  fs::create_directories(dir / "a/b");
  for (const std::string& name : {std::string("../../../../victim"), dir / "victim"}) {
    SCOPED_TRACE(name);
    const std::string sweep = writeSweep(dir, "evil.yaml", "name: " + name + "\nset: {sim.duration: 0.2}\n");
    const Ran r = shell("cd " + (dir / "a/b") + " && " + VMSIM_BINARY + " sweep " + sweep + " -q --no-plot");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("evil.yaml:2:7: key 'name': '" + name + "' is not a plain name"), std::string::npos)
        << r.output;
    EXPECT_EQ(readText(dir / "victim/runs/keep/data.txt"), "precious");
    EXPECT_FALSE(fs::exists(dir / "a/b/out"));
  }
  const std::string sweep = writeSweep(dir, "ok.yaml", "set: {sim.duration: 0.2}\n");
  const Ran r = vmsim("sweep " + sweep + " -q --no-plot --out " + (dir / "victim"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("victim: this directory holds files that vmsim did not write"), std::string::npos)
      << r.output;
  EXPECT_EQ(readText(dir / "victim/runs/keep/data.txt"), "precious");
  EXPECT_FALSE(fs::exists(dir / "victim/results.csv"));
}

// A full disk, as a file-size limit (RLIMIT_FSIZE; SIGXFSZ ignored, so writes fail with EFBIG):
// the runs whose logs do not fit fail; the sweep keeps its progress, and --resume once there is
// room runs only those again, ending with every run ok.
TEST(SweepCli, RunsThatFailedOnAFullDiskRerunOnResume) {
  if (render::findExecutable("prlimit").empty()) GTEST_SKIP() << "prlimit (util-linux) is not installed";
  TempDir dir;
  const std::string sweep = writeSweep(dir, "grid.yaml",
                                       "set: {sim.duration: 2, output.log_every: 1}\n"
                                       "runs:\n"
                                       "  - {label: short log, set: {sim.duration: 0.05}}\n"
                                       "  - {label: long log, set: {controller.gain: 2}}\n"
                                       "  - {label: long log too, set: {controller.gain: 3}}\n");
  const std::string out = dir / "out";
  const std::string args = " sweep " + sweep + " -q --jobs 1 --keep-logs --no-plot --out " + out;
  const Ran full = shell("sh -c 'trap \"\" XFSZ; exec prlimit --fsize=16000 " + std::string(VMSIM_BINARY) + args + "'");
  EXPECT_EQ(full.exit_code, 1) << full.output;  // runs whose outputs could not be written
  EXPECT_NE(full.output.find("2 runs failed"), std::string::npos) << full.output;
  SweepTable t = readSweepCsv(out + "/results.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.text(0, "status"), "ok");
  EXPECT_EQ(t.text(1, "status"), "failed");
  EXPECT_NE(t.text(1, "reason").find("log.csv"), std::string::npos) << t.text(1, "reason");
  EXPECT_TRUE(fs::exists(out + "/progress.csv"));  // kept: there is something to resume

  const Ran resumed = vmsim(args.substr(1) + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  t = readSweepCsv(out + "/results.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t r = 0; r < 3; ++r) EXPECT_EQ(t.text(r, "status"), "ok") << r;
  EXPECT_GT(readText(out + "/runs/0002/log.csv").size(), 16000u);
  EXPECT_FALSE(fs::exists(out + "/progress.csv"));
}

// A second sweep into the same directory leaves nothing of the first that could pass for its
// own: with --no-plot there is no old error_norm.png or runs/, and report.md does not link one.
TEST(SweepCli, ASweepIntoAnEarlierSweepsDirectoryLeavesNoStaleOutputs) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  TempDir dir;
  const std::string sweep = writeSweep(dir, "grid.yaml", kGrid);
  ASSERT_EQ(vmsim("sweep " + sweep + " -q --keep-logs --out " + (dir / "out")).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "out/error_norm.png"));
  ASSERT_TRUE(fs::exists(dir / "out/runs"));
  ASSERT_EQ(vmsim("sweep " + sweep + " -q --no-plot --out " + (dir / "out")).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "out/error_norm.png"));
  EXPECT_FALSE(fs::exists(dir / "out/runs"));
  EXPECT_EQ(readText(dir / "out/report.md").find("error_norm.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out/results.csv"));
}

}  // namespace
}  // namespace vmsim
