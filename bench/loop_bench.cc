#include "bench/loop_bench.h"
#include "bench/stopwatch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/experiment.h"
#include "sim/model/model_cache.h"
#include "sim/plant.h"
#include "sim/step_input_recorder.h"

namespace vmsim {
namespace {

using Clock = BenchClock;

std::filesystem::path benchDir(const std::string& what) {
  return std::filesystem::temp_directory_path() / ("vmsim_bench_" + what + "_" + std::to_string(::getpid()));
}

// Keeps the final state of a run (its qpos), to check that the replay reproduces the run.
class FinalState : public RunObserver {
 public:
  void onFinish(const Plant& p, const RunResult&) override { qpos.assign(p.data()->qpos, p.data()->qpos + p.model()->nq); }
  std::vector<mjtNum> qpos;
};

// The run's loop alone: from the observers' onStart (the plant, controller and log.csv's
// writer set up) to their onFinish, after log.csv's writer has written its last row. Added
// after the run's own observers, so the log's start is outside and its finish inside.
class LoopClock : public RunObserver {
 public:
  void onStart(const Plant&, const Config&) override { start_ = Clock::now(); }
  void onFinish(const Plant&, const RunResult&) override { seconds = secondsSince(start_); }
  double seconds = 0;

 private:
  Clock::time_point start_;
};

}  // namespace

LoopBench benchmarkLoop(const Config& config, int repeats) {
  ModelCache models;
  const std::shared_ptr<const LoadedModel> compiled = models.get(config);
  Config logged = config;
  logged.log_every = 1;
  const std::filesystem::path dir = benchDir("loop");
  LoopBench b;
  const bool dynamic = config.sim.mode == SimMode::Dynamic;
  b.replayed = dynamic;
  // Dynamic mode: the run's physics steps with their recorded inputs (ctrl, applied forces,
  // mocap), replayed by bare mj_step from the same initial state: the same states, contacts
  // and gravity as the closed loop, nothing of vmsim's. Recorded in a run of its own.
  StepInputRecorder inputs;
  FinalState run_end;
  if (dynamic) {
    RunOptions recording;
    recording.models = &models;
    recording.step_inputs = &inputs;
    recording.observers = {&run_end};
    runExperiment(config, recording);
  }
  double bare = std::numeric_limits<double>::infinity(), loop = bare, with_log = bare, run = bare, logged_run = bare;
  for (int rep = 0; rep < repeats; ++rep) {
    RunOptions quiet;
    quiet.models = &models;
    LoopClock loop_clock;
    quiet.observers = {&loop_clock};
    auto t0 = Clock::now();
    const RunResult r = runExperiment(config, quiet);
    run = std::min(run, secondsSince(t0));
    loop = std::min(loop, loop_clock.seconds);
    b.physics_steps = dynamic ? r.physics_steps : r.metrics.ticks;
    if (dynamic && inputs.steps() != b.physics_steps) {
      throw std::runtime_error("vmsim bench: the recorded run made " + std::to_string(inputs.steps()) + " steps, the timed one " +
                               std::to_string(b.physics_steps));
    }

    RunOptions files;
    files.models = &models;
    files.out_dir = dir.string();
    // Each logged run writes into a directory without a log.csv, as a run into a new output
    // directory does: replacing the last repeat's file by rename makes ext4 start writing
    // the new one back at the rename (auto_da_alloc), inside the timed run (measured:
    // 2-4 points of the ratio; docs/performance.md).
    std::filesystem::remove(dir / "log.csv");
    files.write_summary = false;
    files.observers = {&loop_clock};
    t0 = Clock::now();
    const RunResult rl = runExperiment(logged, files);
    logged_run = std::min(logged_run, secondsSince(t0));
    with_log = std::min(with_log, loop_clock.seconds);
    const long logged_steps = dynamic ? rl.physics_steps : rl.metrics.ticks;
    if (logged_steps != b.physics_steps) {
      throw std::runtime_error("vmsim bench: the logged run made " + std::to_string(logged_steps) + " steps, the unlogged " +
                               std::to_string(b.physics_steps) + " (" + toString(rl.status) + ": " + rl.reason + ")");
    }

    Plant plant(config, compiled.get());  // the run's initial state
    const mjModel* m = plant.model();
    mjData* d = plant.data();
    t0 = Clock::now();
    if (dynamic) {
      for (long s = 0; s < b.physics_steps; ++s) {
        inputs.apply(m, d, s);
        mj_step(m, d);
      }
    } else {  // kinematic mode has no physics steps: mj_step of the initial state, for scale only
      for (long s = 0; s < b.physics_steps; ++s) mj_step(m, d);
    }
    bare = std::min(bare, secondsSince(t0));
    if (dynamic) {
      b.replay_deviation = 0;
      for (int i = 0; i < m->nq; ++i) {
        b.replay_deviation = std::max(b.replay_deviation, std::abs(d->qpos[i] - run_end.qpos[static_cast<size_t>(i)]));
      }
    }
  }
  std::filesystem::remove_all(dir);
  const double n = static_cast<double>(b.physics_steps);
  b.bare_steps_per_s = n / bare;
  b.loop_steps_per_s = n / loop;
  b.logged_steps_per_s = n / with_log;
  b.run_steps_per_s = n / run;
  b.logged_run_steps_per_s = n / logged_run;
  b.setup_ms = 1e3 * (run - loop);
  b.logged_setup_ms = 1e3 * (logged_run - with_log);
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
