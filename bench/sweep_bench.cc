#include "bench/sweep_bench.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <sys/resource.h>
#include <unistd.h>

#include "sweep/sweep_metrics.h"
#include "sweep/sweep_runner.h"

namespace vmsim {
namespace {

long peakRssKib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

long currentRssKib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace

TemporaryRunsDir::TemporaryRunsDir(bool on) {
  if (!on) return;
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("vmsim_bench_sweep_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  path = p.string();
}

TemporaryRunsDir::~TemporaryRunsDir() {
  std::error_code ignored;
  if (!path.empty()) std::filesystem::remove_all(path, ignored);
}

SweepBenchFigures benchmarkSweep(const SweepSpec& spec, const std::vector<int>& jobs_list, int repeat,
                                 bool share_models, const std::string& runs_dir) {
  // Each job its own index, so each logged run writes into a new directory, as every run of
  // `vmsim sweep --keep-logs` does (replacing a repeat's files would time ext4's deletes).
  std::vector<SweepJob> jobs;
  for (int r = 0; r < std::max(1, repeat); ++r) {
    for (const SweepRun& run : spec.runs) jobs.push_back({jobs.size(), loadSweepRunConfig(spec, run)});
  }
  SweepBenchFigures f;
  f.runs_in_sweep = spec.runs.size();
  f.rss_before_kib = currentRssKib();
  const int ticks_metric = findSweepMetric("control_ticks");
  for (int j : jobs_list) {
    SweepRunnerOptions o;
    o.jobs = j;
    o.share_models = share_models;
    // One directory per measurement: no measurement replaces another's files.
    if (!runs_dir.empty()) o.runs_dir = runs_dir + "/jobs_" + std::to_string(f.points.size());
    const auto start = std::chrono::steady_clock::now();
    const std::vector<SweepRunRecord> records = runSweepJobs(jobs, o);
    SweepBenchPoint p;
    p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.jobs = effectiveJobs(j);
    p.runs = records.size();
    double ticks = 0;
    for (const SweepRunRecord& r : records) {
      if (!r.metrics.empty() &&
          r.metrics[static_cast<size_t>(ticks_metric)] == r.metrics[static_cast<size_t>(ticks_metric)]) {
        ticks += r.metrics[static_cast<size_t>(ticks_metric)];
      }
      f.model_bytes_per_run = std::max(f.model_bytes_per_run, r.model_bytes);
    }
    p.runs_per_s = p.wall_s > 0 ? static_cast<double>(p.runs) / p.wall_s : 0;
    p.ticks_per_s = p.wall_s > 0 ? ticks / p.wall_s : 0;
    p.peak_rss_kib = peakRssKib();
    if (!f.points.empty() && f.points.front().runs_per_s > 0) {
      p.speedup = p.runs_per_s / f.points.front().runs_per_s;
      p.efficiency = p.speedup / (static_cast<double>(p.jobs) / f.points.front().jobs);
    }
    f.points.push_back(p);
  }
  return f;
}

}  // namespace vmsim
