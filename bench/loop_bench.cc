#include "bench/loop_bench.h"
#include "bench/stopwatch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/experiment.h"
#include "sim/model_cache.h"
#include "sim/plant.h"

namespace vmsim {
namespace {

using Clock = BenchClock;

std::filesystem::path benchDir(const std::string& what) {
  return std::filesystem::temp_directory_path() / ("vmsim_bench_" + what + "_" + std::to_string(::getpid()));
}

}  // namespace

LoopBench benchmarkLoop(const Config& config, int repeats) {
  ModelCache models;
  const std::shared_ptr<const LoadedModel> compiled = models.get(config);
  Config logged = config;
  logged.log_every = 1;
  const std::filesystem::path dir = benchDir("loop");
  LoopBench b;
  b.bare_gravity_off = config.vehicle.type == VehicleType::None && config.low_level.gravity_compensation;
  const bool dynamic = config.sim.mode == SimMode::Dynamic;
  double bare = std::numeric_limits<double>::infinity(), loop = bare, with_log = bare;
  for (int rep = 0; rep < repeats; ++rep) {
    // The closed loop first tells how many physics steps (or ticks) a run has.
    RunOptions quiet;
    quiet.models = &models;
    auto t0 = Clock::now();
    const RunResult r = runExperiment(config, quiet);
    loop = std::min(loop, secondsSince(t0));
    b.physics_steps = dynamic ? r.physics_steps : r.metrics.ticks;

    RunOptions files;
    files.models = &models;
    files.out_dir = dir.string();
    files.write_summary = false;
    t0 = Clock::now();
    const RunResult rl = runExperiment(logged, files);
    with_log = std::min(with_log, secondsSince(t0));
    const long logged_steps = dynamic ? rl.physics_steps : rl.metrics.ticks;
    if (logged_steps != b.physics_steps) {
      throw std::runtime_error("vmsim bench: the logged run made " + std::to_string(logged_steps) + " steps, the unlogged " +
                               std::to_string(b.physics_steps) + " (" + toString(rl.status) + ": " + rl.reason + ")");
    }

    Plant plant(config, compiled.get());  // the run's initial state
    mjModel* m = plant.mutableModel();
    if (b.bare_gravity_off) m->opt.disableflags |= mjDSBL_GRAVITY;
    mjData* d = plant.data();
    t0 = Clock::now();
    for (long s = 0; s < b.physics_steps; ++s) mj_step(m, d);
    bare = std::min(bare, secondsSince(t0));
  }
  std::filesystem::remove_all(dir);
  const double n = static_cast<double>(b.physics_steps);
  b.bare_steps_per_s = n / bare;
  b.loop_steps_per_s = n / loop;
  b.logged_steps_per_s = n / with_log;
  return b;
}

long runPeakRssKib(const Config& config, double duration) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    int code = 0;
    try {
      Config c = config;
      c.sim.duration = duration;
      c.log_every = 1;
      const std::filesystem::path dir = benchDir("rss");
      RunOptions o;
      o.out_dir = dir.string();
      runExperiment(c, o);
      std::filesystem::remove_all(dir);
    } catch (...) {
      code = 1;
    }
    ::_exit(code);
  }
  int status = 0;
  rusage usage{};
  if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_maxrss;  // KiB on Linux
}

}  // namespace vmsim
