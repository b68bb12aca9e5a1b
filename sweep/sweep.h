// A whole sweep: expand, load and check every run's config (nothing runs if one is bad),
// run this shard's runs in parallel, write the deterministic outputs.
//   <out>/results.csv, report.md, sweep.json   (sweep_results.h; identical for any --jobs)
//   <out>/timing.csv                           wall time and MuJoCo memory per run (varies)
//   <out>/runs/<index>/log.csv, summary.json   only with write_logs
//   <out>/progress.csv, progress.json          while it runs: every finished run's results.csv row,
//                                              appended as it finishes, and which sweep and shard
//                                              they are of; removed once the sweep is complete.
//                                              A sweep killed or interrupted, or with failed
//                                              runs, leaves them, and `resume` runs only the
//                                              runs not ok or diverged in them.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/io/output_lock.h"
#include "sweep/sweep_results.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_spec.h"

namespace vmsim {

struct SweepSettings {
  std::string out_dir;                        // "" = write nothing
  int jobs = 0;                               // worker threads; <= 0: all cores
  Shard shard;                                // default 0/1: every run
  bool write_logs = false;                    // per-run log.csv and summary.json under <out>/runs/
  bool link_plot = true;                      // report.md links error_norm.png (the caller draws it)
  bool preflight = true;                      // build each run's plant and one tick before running any
  const std::atomic<bool>* cancel = nullptr;  // Ctrl-C: finished runs are kept, running ones recorded as cancelled
  bool allow_large = false;                   // skip the run-size limits of core/config/run_size.h (--allow-large)
  bool resume = false;                        // keep the runs in <out>/progress.csv, run the others
  std::function<void(const SweepRunRecord&, std::size_t done, std::size_t total)> on_run_done;
};

struct SweepOutcome {
  SweepTable table;
  SweepInfo info;
  std::vector<SweepRunRecord> records;  // this shard's runs, in index order ("" status: never started)
  bool cancelled = false;
  int jobs = 1;             // worker threads used
  double wall_time = 0;     // [s] of the runs (without loading and writing)
  std::string runs_dir;     // "<out>/runs" when logs were written, else ""
  std::size_t resumed = 0;  // runs taken from <out>/progress.csv (resume)
  // The lock on <out> (core/io/output_lock.h), taken once every run has passed the preflight and
  // held while the outcome lives, so the caller's outputs (the plot) are written under it too.
  std::shared_ptr<const OutputLock> lock;
};

// The sweep output directories are vmsim's own: one it creates or finds empty gets the marker
// file kSweepDirMarker; it removes or overwrites files only in a directory with that marker
// and refuses any other non-empty directory (so --out or a sweep name never makes it delete
// a user's files).
extern const char* const kSweepDirMarker;  // ".vmsim-sweep"
// Throws ConfigError unless `dir` does not exist, is an empty directory or holds the marker.
void checkSweepOutputDir(const std::string& dir);
// checkSweepOutputDir, then creates `dir` and writes the marker (throws std::runtime_error).
void claimSweepOutputDir(const std::string& dir);

// Throws ConfigError (bad sweep or config, nothing run or written; resume with the progress
// of another sweep or shard) or std::runtime_error. on_run_done's done/total count the
// resumed runs too.
SweepOutcome runSweep(const SweepSpec& spec, const SweepSettings& settings);

// Writes results.csv, report.md and sweep.json into `dir` (each atomically); claims `dir` first
// (claimSweepOutputDir).
void writeSweepOutputs(const std::string& dir, const SweepTable& table, const SweepInfo& info, bool link_plot = true);

}  // namespace vmsim
