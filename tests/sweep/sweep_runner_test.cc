#include "sweep/sweep_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/io/number_format.h"
#include "sweep/sweep.h"
#include "sweep/sweep_merge.h"
#include "tests/sweep/sweep_test_support.h"

namespace vmsim {
namespace {

using testing::readText;
using testing::TempDir;
using testing::writeSweep;

// 8 short runs over gain, feedforward and method (planar arm on a circle).
const char* kSmallGrid =
    "set: {sim.duration: 1.5}\n"
    "grid:\n"
    "  controller.method: [inverse, dls]\n"
    "  controller.feedforward: [true, false]\n"
    "  controller.gain: [1, 10]\n";

TEST(SweepRunner, ParallelForVisitsEveryIndexOnceAndRethrowsTheLowestError) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> hits(50);
    parallelFor(50, threads, nullptr, [&](size_t i) { hits[i]++; });
    for (auto& h : hits) EXPECT_EQ(h.load(), 1);
  }
  try {
    parallelFor(20, 3, nullptr, [](size_t i) {
      if (i == 7 || i == 13) throw std::runtime_error("bad " + std::to_string(i));
    });
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "bad 7");
  }
  EXPECT_EQ(effectiveJobs(3), 3);
  EXPECT_GE(effectiveJobs(0), 1);
}

TEST(SweepRunner, Jobs1AndJobs2GiveByteIdenticalResults) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", kSmallGrid));
  ASSERT_EQ(spec.runs.size(), 8u);
  std::string csv[2], report[2], info[2];
  for (int j = 1; j <= 2; ++j) {
    SweepSettings s;
    s.out_dir = dir / ("jobs" + std::to_string(j));
    s.jobs = j;
    const SweepOutcome out = runSweep(spec, s);
    EXPECT_EQ(out.jobs, j);
    EXPECT_EQ(out.table.rows.size(), 8u);
    EXPECT_TRUE(out.info.complete);
    csv[j - 1] = readText(s.out_dir + "/results.csv");
    report[j - 1] = readText(s.out_dir + "/report.md");
    info[j - 1] = readText(s.out_dir + "/sweep.json");
    EXPECT_TRUE(std::filesystem::exists(s.out_dir + "/timing.csv"));
    EXPECT_FALSE(std::filesystem::exists(s.out_dir + "/runs"));  // no logs asked for
  }
  EXPECT_FALSE(csv[0].empty());
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_EQ(report[0], report[1]);
  EXPECT_EQ(info[0], info[1]);
  // The rows are the runs in index order with their parameters.
  const SweepTable t = readSweepCsv(dir / "jobs2/results.csv");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    EXPECT_EQ(t.rowIndex(r), r);
    EXPECT_EQ(t.text(r, "status"), "ok");
    EXPECT_EQ(t.text(r, "label"), spec.runs[r].label);
  }
  EXPECT_EQ(t.text(5, "controller.method"), "dls");
  EXPECT_EQ(t.text(5, "controller.feedforward"), "true");  // 5 = (1, 0, 1) in radix (2, 2, 2)
  EXPECT_EQ(t.text(5, "controller.gain"), "10");
  EXPECT_EQ(t.text(6, "controller.feedforward"), "false");
  EXPECT_EQ(t.text(6, "controller.gain"), "1");
}

TEST(SweepRunner, ARunEqualsTheSameConfigRunAlone) {
  // The sweep adds no second code path: its metrics are those of runExperiment on the config.
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", kSmallGrid));
  SweepSettings s;
  s.jobs = 2;
  const SweepOutcome out = runSweep(spec, s);
  const RunResult alone = runExperiment(loadSweepRunConfig(spec, spec.runs[6]), RunOptions{});
  EXPECT_EQ(out.table.text(6, "rms_position_error_m"), formatNumber(alone.metrics.rms_position_error));
  EXPECT_EQ(out.table.text(6, "final_position_error_m"), formatNumber(alone.metrics.final_position_error));
}

// The whole sweep on 2 threads into `out`: the reference the sharded and resumed sweeps must equal.
void runFullSweep(const SweepSpec& spec, const std::string& out) {
  SweepSettings full;
  full.out_dir = out;
  full.jobs = 2;
  runSweep(spec, full);
}

TEST(SweepRunner, MergedShardsEqualTheFullSweep) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", kSmallGrid));
  runFullSweep(spec, dir / "full");
  std::vector<std::string> shard_dirs;
  std::set<size_t> seen;
  for (int i = 0; i < 3; ++i) {
    SweepSettings s;
    s.out_dir = dir / ("shard" + std::to_string(i));
    s.shard = parseShard(std::to_string(i) + "/3");
    s.jobs = 1;
    const SweepOutcome out = runSweep(spec, s);
    EXPECT_EQ(out.info.shard, std::to_string(i) + "/3");
    for (size_t r = 0; r < out.table.rows.size(); ++r) {
      EXPECT_EQ(out.table.rowIndex(r) % 3, static_cast<size_t>(i));
      seen.insert(out.table.rowIndex(r));
    }
    shard_dirs.push_back(s.out_dir);
  }
  EXPECT_EQ(seen.size(), 8u);
  const SweepMerge m = mergeSweepDirs({shard_dirs[2], shard_dirs[0], shard_dirs[1]});  // any order
  EXPECT_TRUE(m.missing.empty());
  writeSweepOutputs(dir / "merged", m.table, m.info);
  EXPECT_EQ(readText(dir / "merged/results.csv"), readText(dir / "full/results.csv"));
  EXPECT_EQ(readText(dir / "merged/report.md"), readText(dir / "full/report.md"));
  EXPECT_EQ(readText(dir / "merged/sweep.json"), readText(dir / "full/sweep.json"));
  // A missing shard is reported; a different sweep is refused.
  const SweepMerge partial = mergeSweepDirs({shard_dirs[0], shard_dirs[1]});
  EXPECT_EQ(partial.missing, (std::vector<size_t>{2, 5}));
  EXPECT_FALSE(partial.info.complete);
  const SweepSpec other = loadSweepFile(writeSweep(dir, "other.yaml", kSmallGrid), {"sim.duration=1"});
  SweepSettings o;
  o.out_dir = dir / "other";
  o.shard = parseShard("2/3");
  runSweep(other, o);
  EXPECT_THROW(mergeSweepDirs({shard_dirs[0], shard_dirs[1], dir / "other"}), ConfigError);
}

// A sweep killed after some runs leaves progress.csv / progress.json; resuming runs only the
// others and ends with outputs byte-identical to an uninterrupted sweep. Simulated here by
// writing the progress a killed sweep leaves: runs 0, 3 and 5 finished, and a row cut short
// by the kill, which is dropped.
TEST(SweepRunner, ResumeRunsOnlyTheUnfinishedRunsAndEqualsTheFullSweep) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", kSmallGrid));
  runFullSweep(spec, dir / "full");
  EXPECT_FALSE(std::filesystem::exists(dir / "full/progress.csv"));  // removed once complete
  const SweepTable t = readSweepCsv(dir / "full/results.csv");

  std::filesystem::create_directories(dir / "killed");
  testing::writeText(dir / "killed/" + kSweepDirMarker, "");  // the killed sweep had made the directory
  SweepTable finished;
  finished.columns = t.columns;
  for (size_t r : {3u, 0u, 5u}) finished.rows.push_back(t.rows[r]);  // completion order
  std::string csv = sweepCsv(finished);
  const std::string row1 = sweepCsv(SweepTable{t.columns, {t.rows[1]}});
  csv += row1.substr(row1.find('\n') + 1, 25);  // the kill cut this row short
  testing::writeText(dir / "killed/progress.csv", csv);
  testing::writeText(dir / "killed/progress.json", "{\"format\": \"vmsim-sweep-progress-1\", \"fingerprint\": \"" +
                                                       spec.fingerprint +
                                                       "\", \"shard\": \"0/1\", \"total_runs\": 8}\n");
  SweepSettings resume;
  resume.out_dir = dir / "killed";
  resume.jobs = 2;
  resume.resume = true;
  std::set<size_t> ran;
  resume.on_run_done = [&](const SweepRunRecord& r, std::size_t, std::size_t) { ran.insert(r.index); };
  const SweepOutcome out = runSweep(spec, resume);
  EXPECT_EQ(out.resumed, 3u);
  EXPECT_EQ(ran, (std::set<size_t>{1, 2, 4, 6, 7}));
  EXPECT_EQ(readText(dir / "killed/results.csv"), readText(dir / "full/results.csv"));
  EXPECT_EQ(readText(dir / "killed/report.md"), readText(dir / "full/report.md"));
  EXPECT_EQ(readText(dir / "killed/sweep.json"), readText(dir / "full/sweep.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "killed/progress.csv"));

  // The progress of another sweep (or shard) is refused, naming the file.
  testing::writeText(dir / "killed/progress.csv", sweepCsv(finished));
  testing::writeText(dir / "killed/progress.json", "{\"fingerprint\": \"0123456789abcdef\", \"shard\": \"0/1\"}\n");
  try {
    runSweep(spec, resume);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("progress.json: the progress in this directory is of another sweep"),
              std::string::npos)
        << e.what();
  }
}

// A run that failed (an exception: a full disk, an unwritable log) is not done: --resume runs
// it again. It used to be journaled as finished, so the resumed sweep kept its failed row.
TEST(SweepRunner, ResumeRerunsTheRunsThatFailed) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", kSmallGrid));
  runFullSweep(spec, dir / "full");
  const SweepTable t = readSweepCsv(dir / "full/results.csv");
  std::filesystem::create_directories(dir / "full_disk");
  testing::writeText(dir / "full_disk/" + kSweepDirMarker, "");
  SweepTable journal;
  journal.columns = t.columns;
  journal.rows = {t.rows[0], t.rows[3]};
  const std::size_t status =
      static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), "status") - t.columns.begin());
  journal.rows[1][status] = "failed";  // run 3 could not write its log
  testing::writeText(dir / "full_disk/progress.csv", sweepCsv(journal));
  testing::writeText(dir / "full_disk/progress.json", "{\"format\": \"vmsim-sweep-progress-1\", \"fingerprint\": \"" +
                                                          spec.fingerprint +
                                                          "\", \"shard\": \"0/1\", \"total_runs\": 8}\n");
  SweepSettings resume;
  resume.out_dir = dir / "full_disk";
  resume.jobs = 2;
  resume.resume = true;
  std::set<size_t> ran;
  resume.on_run_done = [&](const SweepRunRecord& r, std::size_t, std::size_t) { ran.insert(r.index); };
  const SweepOutcome out = runSweep(spec, resume);
  EXPECT_EQ(out.resumed, 1u);
  EXPECT_EQ(ran, (std::set<size_t>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(readText(dir / "full_disk/results.csv"), readText(dir / "full/results.csv"));
}

// A sweep killed with --keep-logs leaves the temporary files it was writing
// (runs/NNNN/log.csv.tmp.<pid>); --resume removes those of dead processes, and only those.
TEST(SweepRunner, ResumeRemovesTheTemporaryFilesOfAKilledSweep) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", kSmallGrid));
  const pid_t child = fork();  // a process id that is surely gone: a child that has exited
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  waitpid(child, nullptr, 0);
  const std::string dead = std::to_string(child);
  const std::string out = dir / "killed";
  for (const char* d : {"/runs/0000", "/runs/0001", "/runs/0002"}) std::filesystem::create_directories(out + d);
  testing::writeText(out + "/" + kSweepDirMarker, "");
  // core/io/atomic_file.h names temporaries "<output>.tmp.<pid>.<n>[.ext]".
  const std::vector<std::string> stale = {"/runs/0001/log.csv.tmp." + dead + ".0",
                                          "/runs/0000/summary.json.tmp." + dead + ".1",
                                          "/progress.csv.tmp." + dead + ".2", "/error_norm.png.tmp." + dead + ".3.png"};
  const std::vector<std::string> kept = {"/runs/0002/log.csv.tmp.1.0",  // pid 1 is alive: not ours to remove
                                         "/runs/0002/notes.tmp." + dead + ".0", "/runs/0002/log.csv.tmp.x.0"};
  for (const std::string& f : stale) testing::writeText(out + f, "partial");
  for (const std::string& f : kept) testing::writeText(out + f, "keep");
  SweepSettings resume;
  resume.out_dir = out;
  resume.jobs = 2;
  resume.resume = true;
  resume.write_logs = true;
  runSweep(spec, resume);
  for (const std::string& f : stale) EXPECT_FALSE(std::filesystem::exists(out + f)) << f;
  for (const std::string& f : kept) EXPECT_TRUE(std::filesystem::exists(out + f)) << f;
  EXPECT_TRUE(std::filesystem::exists(out + "/runs/0001/log.csv"));
}

// vmsim removes and overwrites files only in sweep output directories it made (marked with
// kSweepDirMarker): a directory of someone else's files is refused before anything runs.
TEST(SweepRunner, ADirectoryVmsimDidNotMakeIsNeverWrittenInto) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "grid.yaml", "runs: [{label: a}]\nset: {sim.duration: 0.2}\n"));
  std::filesystem::create_directories(dir / "theirs/runs/keep");
  testing::writeText(dir / "theirs/runs/keep/data.txt", "precious");
  testing::writeText(dir / "theirs/report.md", "mine");
  SweepSettings s;
  s.out_dir = dir / "theirs";
  s.write_logs = true;
  try {
    runSweep(spec, s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("theirs: this directory holds files that vmsim did not write"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(readText(dir / "theirs/runs/keep/data.txt"), "precious");
  EXPECT_EQ(readText(dir / "theirs/report.md"), "mine");
  EXPECT_THROW(writeSweepOutputs(dir / "theirs", SweepTable{}, SweepInfo{}), ConfigError);  // merge --out too
  EXPECT_EQ(readText(dir / "theirs/report.md"), "mine");
  // An empty directory is taken and marked; a marked one is reused.
  std::filesystem::create_directories(dir / "empty");
  s.out_dir = dir / "empty";
  EXPECT_EQ(runSweep(spec, s).table.rows.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(dir / "empty/" + kSweepDirMarker));
  EXPECT_EQ(runSweep(spec, s).table.rows.size(), 1u);
}

TEST(SweepRunner, ADivergingRunIsRecordedAndTheOthersComplete) {
  TempDir dir;
  const SweepSpec spec =
      loadSweepFile(writeSweep(dir, "div.yaml",
                               "set: {sim.duration: 2}\n"
                               "runs:\n"
                               "  - {label: fine}\n"
                               "  - {label: tiny divergence bound, set: {sim.divergence_error: 1.0e-4}}\n"
                               "  - {label: unstable gain, set: {controller.gain: 1000, sim.divergence_error: 1.0}}\n"
                               "  - {label: also fine, set: {controller.gain: 5}}\n"));
  SweepSettings s;
  s.out_dir = dir / "out";
  s.jobs = 2;
  const SweepOutcome out = runSweep(spec, s);
  ASSERT_EQ(out.table.rows.size(), 4u);
  EXPECT_EQ(out.table.text(0, "status"), "ok");
  EXPECT_EQ(out.table.text(1, "status"), "diverged");
  EXPECT_NE(out.table.text(1, "reason").find("sim.divergence_error"), std::string::npos) << out.table.text(1, "reason");
  EXPECT_DOUBLE_EQ(out.table.number(1, "sim_time_s"), 0.0);  // the first tick already exceeds it
  // K dt = 1000 * 0.01 = 10 > 2: the discrete loop e_{k+1} = (1 - K dt) e_k is unstable.
  EXPECT_EQ(out.table.text(2, "status"), "diverged");
  EXPECT_LT(out.table.number(2, "sim_time_s"), 2.0);
  EXPECT_EQ(out.table.text(3, "status"), "ok");
  EXPECT_DOUBLE_EQ(out.table.number(3, "sim_time_s"), 2.0);
  EXPECT_TRUE(out.info.complete);
  const std::string md = readText(dir / "out/report.md");
  EXPECT_NE(md.find("- run 1 (tiny divergence bound): diverged: position error"), std::string::npos) << md;
}

TEST(SweepRunner, CancelKeepsFinishedRunsAndStopsTheRunningOne) {
  TempDir dir;
  // Run 0 is short; run 1 would take minutes; runs 2 and 3 never start.
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "long.yaml",
                                                  "set: {sim.duration: 3000, sim.control_every: 1}\n"
                                                  "runs:\n"
                                                  "  - {label: short, set: {sim.duration: 0.5}}\n"
                                                  "  - {label: long, set: {controller.gain: 2}}\n"
                                                  "  - {label: never a, set: {controller.gain: 3}}\n"
                                                  "  - {label: never b, set: {controller.gain: 4}}\n"));
  std::atomic<bool> cancel{false};
  SweepSettings s;
  s.out_dir = dir / "out";
  s.jobs = 1;
  s.cancel = &cancel;
  s.on_run_done = [&](const SweepRunRecord& r, size_t, size_t) {
    if (r.index == 0) {
      std::thread([&cancel] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        cancel.store(true);
      }).detach();
    }
  };
  const auto start = std::chrono::steady_clock::now();
  const SweepOutcome out = runSweep(spec, s);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  EXPECT_TRUE(out.cancelled);
  ASSERT_EQ(out.records.size(), 4u);
  EXPECT_EQ(out.records[0].status, "ok");
  EXPECT_EQ(out.records[1].status, "cancelled");
  EXPECT_NE(out.records[1].reason.find("cancelled at t ="), std::string::npos);
  EXPECT_FALSE(out.records[2].started());
  EXPECT_FALSE(out.records[3].started());
  const SweepTable t = readSweepCsv(dir / "out/results.csv");  // well-formed, finished rows kept
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(0, "status"), "ok");
  EXPECT_EQ(t.text(1, "status"), "cancelled");
  EXPECT_LT(t.number(1, "sim_time_s"), 3000.0);
  EXPECT_FALSE(readSweepInfo(dir / "out/sweep.json").complete);
  EXPECT_NE(readText(dir / "out/report.md").find("Incomplete"), std::string::npos);
}

TEST(SweepRunner, LogsGoToOneDirectoryPerRun) {
  TempDir dir;
  const SweepSpec spec =
      loadSweepFile(writeSweep(dir, "g.yaml", "set: {sim.duration: 0.2}\ngrid: {controller.gain: [1, 2, 3]}\n"));
  SweepSettings s;
  s.out_dir = dir / "out";
  s.write_logs = true;
  const SweepOutcome out = runSweep(spec, s);
  EXPECT_EQ(out.runs_dir, dir / "out/runs");
  for (size_t i = 0; i < 3; ++i) {
    const std::string run = sweepRunDir(out.runs_dir, i);
    EXPECT_TRUE(std::filesystem::exists(run + "/log.csv")) << run;
    EXPECT_TRUE(std::filesystem::exists(run + "/summary.json")) << run;
  }
  EXPECT_EQ(sweepRunDir("x/runs", 7), "x/runs/0007");
  EXPECT_GT(out.records[0].model_bytes, 0);
}

TEST(SweepRunner, PreflightRejectsABadRunBeforeAnyRuns) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(
      writeSweep(dir, "p.yaml", "runs:\n  - {label: ok}\n  - {label: bad site, set: {model.site: nosuch}}\n"));
  SweepSettings s;
  s.out_dir = dir / "out";
  try {
    runSweep(spec, s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("run 1 (bad site)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("site 'nosuch' not found"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out/results.csv"));
}

}  // namespace
}  // namespace vmsim
