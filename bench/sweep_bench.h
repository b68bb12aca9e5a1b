// Sweep throughput and memory (measured, never asserted in tests): the same runs on 1, 2, ...
// worker threads, no files written, runs/s and the speed-up over the first thread count;
// memory as MuJoCo's buffers per run and the process's peak RSS growth.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sweep/sweep_spec.h"

namespace vmsim {

struct SweepBenchPoint {
  int jobs = 1;
  std::size_t runs = 0;  // runs executed (the sweep's runs x repeat)
  double wall_s = 0;     // [s]
  double runs_per_s = 0;
  double ticks_per_s = 0;  // control ticks of all runs per wall second
  double speedup = 1;      // runs_per_s / runs_per_s of the first point
  double efficiency = 1;   // speedup / (jobs / jobs of the first point)
  long peak_rss_kib = 0;   // process peak RSS after this point [KiB] (getrusage)
};

struct SweepBenchFigures {
  std::vector<SweepBenchPoint> points;
  long rss_before_kib = 0;       // current RSS before the first point (configs loaded) [KiB]
  long model_bytes_per_run = 0;  // mjModel + mjData buffers + stack of one run [bytes], the largest
  std::size_t runs_in_sweep = 0;
};

// Loads every run of `spec`, then for each entry of `jobs_list` runs them all `repeat` times;
// share_models: each distinct model compiled once per measurement (as vmsim sweep), else per run.
// A directory for a logged measurement's run files (<tmp>/vmsim_bench_sweep_<pid>), removed
// with it; path "" when off.
struct TemporaryRunsDir {
  explicit TemporaryRunsDir(bool on);
  ~TemporaryRunsDir();
  TemporaryRunsDir(const TemporaryRunsDir&) = delete;
  TemporaryRunsDir& operator=(const TemporaryRunsDir&) = delete;
  std::string path;
};

// runs_dir "": no files; else each run writes its log.csv and summary.json under it, as
// `vmsim sweep --keep-logs` does (the caller removes it).
SweepBenchFigures benchmarkSweep(const SweepSpec& spec, const std::vector<int>& jobs_list, int repeat,
                                 bool share_models = true, const std::string& runs_dir = "");

}  // namespace vmsim
