// Runs many experiments on a pool of worker threads: each run is runExperiment() on its own
// Config (its own Plant, mjModel and mjData), so runs are independent and deterministic;
// results come back in job order whatever the thread count or finishing order.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "sim/experiment.h"

namespace vmsim {

struct SweepJob {
  std::size_t index = 0;  // the run's index in the sweep (names its output directory)
  Config config;
};

// What a run left behind. status: "ok" | "diverged" | "cancelled" | "failed" (an exception),
// or "" when it never started (the sweep was cancelled first).
struct SweepRunRecord {
  std::size_t index = 0;
  std::string status;
  std::string reason;           // why it diverged / failed / was cancelled
  std::vector<double> metrics;  // sweepMetricValues(), in sweepMetrics() order
  // The run's metrics beyond sweepMetrics() (RunMetricsObserver, sweep_metrics.h), by name.
  std::map<std::string, double> run_metrics;
  double wall_time = 0;  // [s]
  long model_bytes = 0;  // mjModel + mjData buffers and stack of the run [bytes]
  bool started() const { return !status.empty(); }
};

struct SweepRunnerOptions {
  int jobs = 0;                               // worker threads; <= 0: all cores
  const std::atomic<bool>* cancel = nullptr;  // set: no new runs start, running ones stop at their next tick
  bool allow_large = false;                   // skip the run-size limits (--allow-large)
  std::string runs_dir;                       // "": no per-run files; else <runs_dir>/<index>/{log.csv,summary.json}
  bool share_models = true;  // compile each distinct model once, runs copy it (sim/model/model_cache.h)
  // Called after each run, serialized (one call at a time), from a worker thread.
  std::function<void(const SweepRunRecord& record, std::size_t done, std::size_t total)> on_run_done;
};

// The number of worker threads `jobs` means (<= 0: std::thread::hardware_concurrency()).
int effectiveJobs(int jobs);

// Runs every job; returns one record per job, in job order.
std::vector<SweepRunRecord> runSweepJobs(const std::vector<SweepJob>& jobs, const SweepRunnerOptions& options);

// Calls fn(i) for i in [0, n) on `threads` worker threads (each i once); stops handing out
// new i once `cancel` is set. The first exception thrown by fn (lowest i) is re-thrown after all
// threads have stopped.
void parallelFor(std::size_t n, int threads, const std::atomic<bool>* cancel,
                 const std::function<void(std::size_t)>& fn);

// The per-run output directory: <runs_dir>/<index, zero-padded to 4 digits>.
std::string sweepRunDir(const std::string& runs_dir, std::size_t index);

}  // namespace vmsim
