#include "sweep/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "sim/model/model_cache.h"
#include "sweep/sweep_metrics.h"

namespace vmsim {
namespace {

// Records the run's MuJoCo memory at start (the model and data are allocated once per run).
class MemoryObserver : public RunObserver {
 public:
  void onStart(const Plant& plant, const Config&) override {
    const mjModel* m = plant.model();
    const mjData* d = plant.data();
    bytes = static_cast<long>(m->nbuffer) + static_cast<long>(d->nbuffer) +
            static_cast<long>(d->nstack) * static_cast<long>(sizeof(mjtNum));
  }
  long bytes = 0;
};

}  // namespace

int effectiveJobs(int jobs) {
  if (jobs > 0) return jobs;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

std::string sweepRunDir(const std::string& runs_dir, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04zu", index);
  return (std::filesystem::path(runs_dir) / name).string();
}

void parallelFor(std::size_t n, int threads, const std::atomic<bool>* cancel,
                 const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::size_t error_index = n;
  auto worker = [&] {
    for (;;) {
      if (cancel && cancel->load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
      }
    }
  };
  const std::size_t count =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(n, 1));
  if (count <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(count);
    for (std::size_t t = 0; t < count; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

std::vector<SweepRunRecord> runSweepJobs(const std::vector<SweepJob>& jobs, const SweepRunnerOptions& options) {
  std::vector<SweepRunRecord> records(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) records[i].index = jobs[i].index;
  std::mutex done_mutex;
  std::size_t done = 0;
  ModelCache models;  // each distinct model compiled once; every run starts from a copy
  parallelFor(jobs.size(), effectiveJobs(options.jobs), options.cancel, [&](std::size_t i) {
    const SweepJob& job = jobs[i];
    SweepRunRecord& rec = records[i];  // each slot written by one thread only
    const auto start = std::chrono::steady_clock::now();
    MemoryObserver memory;
    RunMetricsObserver run_metrics;
    RunOptions ro;
    ro.cancel = options.cancel;
    ro.allow_large = options.allow_large;
    if (options.share_models) ro.models = &models;
    ro.observers.push_back(&memory);
    ro.observers.push_back(&run_metrics);
    if (!options.runs_dir.empty()) ro.out_dir = sweepRunDir(options.runs_dir, job.index);
    try {
      const RunResult r = runExperiment(job.config, ro);
      rec.status = toString(r.status);
      rec.reason = r.reason;
      rec.metrics = sweepMetricValues(r);
      rec.run_metrics = run_metrics.values(r);
    } catch (const std::exception& e) {
      rec.status = "failed";
      rec.reason = e.what();
      rec.metrics.assign(sweepMetrics().size(), std::numeric_limits<double>::quiet_NaN());
    }
    rec.model_bytes = memory.bytes;
    rec.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard<std::mutex> lock(done_mutex);
    ++done;
    if (options.on_run_done) options.on_run_done(rec, done, jobs.size());
  });
  return records;
}

}  // namespace vmsim
