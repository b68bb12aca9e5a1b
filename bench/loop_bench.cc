#include "bench/loop_bench.h"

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

#include "bench/stopwatch.h"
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
  void onFinish(const Plant& p, const RunResult&) override {
    qpos.assign(p.data()->qpos, p.data()->qpos + p.model()->nq);
  }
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

// The best (least) seconds of each measurement over the repeats.
struct BestTimes {
  double bare = std::numeric_limits<double>::infinity();  // mj_step alone
  double loop = bare, logged_loop = bare;                 // the run's loop alone (LoopClock), without and with log.csv
  double run = bare, logged_run = bare;                   // the whole runExperiment call, without and with log.csv
};

// The physics steps of a run (dynamic mode), or its control ticks (kinematic mode).
long stepsOf(const RunResult& r, bool dynamic) { return dynamic ? r.physics_steps : r.metrics.ticks; }

// One timed runExperiment (`options` with the LoopClock added after its observers): the whole
// call's seconds into *best_run and its loop's into *best_loop, each kept when less.
// The loop's seconds are also appended to *loops (every repeat's, for percentiles).
RunResult timeRun(const Config& config, RunOptions options, double* best_run, double* best_loop,
                  std::vector<double>* loops) {
  LoopClock loop_clock;
  options.observers.push_back(&loop_clock);
  const auto t0 = Clock::now();
  RunResult r = runExperiment(config, options);
  *best_run = std::min(*best_run, secondsSince(t0));
  *best_loop = std::min(*best_loop, loop_clock.seconds);
  loops->push_back(loop_clock.seconds);
  return r;
}

// Bare mj_step from the run's initial state for `steps` steps, timed into *best: in dynamic
// mode with the recorded inputs applied before each step, and then the largest |qpos|
// difference from the run's final state into *deviation; in kinematic mode (no physics
// steps) of the initial state, for scale only.
void timeBareSteps(const Config& config, const LoadedModel* compiled, long steps, const StepInputRecorder* inputs,
                   const std::vector<mjtNum>& run_end_qpos, double* best, double* deviation) {
  const bool dynamic = config.sim.mode == SimMode::Dynamic;
  Plant plant(config, compiled);  // the run's initial state
  const mjModel* m = plant.model();
  mjData* d = plant.data();
  const auto t0 = Clock::now();
  if (dynamic) {
    for (long s = 0; s < steps; ++s) {
      inputs->apply(m, d, s);
      mj_step(m, d);
    }
  } else {
    for (long s = 0; s < steps; ++s) mj_step(m, d);
  }
  *best = std::min(*best, secondsSince(t0));
  if (dynamic) {
    *deviation = 0;
    for (int i = 0; i < m->nq; ++i) {
      *deviation = std::max(*deviation, std::abs(d->qpos[i] - run_end_qpos[static_cast<size_t>(i)]));
    }
  }
}

// The rates [steps/s] of `steps` steps in the best times, and the set-up's share [ms].
void setRates(long steps, const BestTimes& t, LoopBench* b) {
  const double n = static_cast<double>(steps);
  b->bare_steps_per_s = n / t.bare;
  b->loop_steps_per_s = n / t.loop;
  b->logged_steps_per_s = n / t.logged_loop;
  b->run_steps_per_s = n / t.run;
  b->logged_run_steps_per_s = n / t.logged_run;
  b->setup_ms = 1e3 * (t.run - t.loop);
  b->logged_setup_ms = 1e3 * (t.logged_run - t.logged_loop);
}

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
  BestTimes best;
  for (int rep = 0; rep < repeats; ++rep) {
    RunOptions quiet;
    quiet.models = &models;
    b.physics_steps = stepsOf(timeRun(config, quiet, &best.run, &best.loop, &b.loop_seconds), dynamic);
    if (dynamic && inputs.steps() != b.physics_steps) {
      throw std::runtime_error("vmsim bench: the recorded run made " + std::to_string(inputs.steps()) +
                               " steps, the timed one " + std::to_string(b.physics_steps));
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
    const RunResult rl = timeRun(logged, files, &best.logged_run, &best.logged_loop, &b.logged_loop_seconds);
    if (stepsOf(rl, dynamic) != b.physics_steps) {
      throw std::runtime_error("vmsim bench: the logged run made " + std::to_string(stepsOf(rl, dynamic)) +
                               " steps, the unlogged " + std::to_string(b.physics_steps) + " (" + toString(rl.status) +
                               ": " + rl.reason + ")");
    }

    timeBareSteps(config, compiled.get(), b.physics_steps, &inputs, run_end.qpos, &best.bare, &b.replay_deviation);
  }
  std::filesystem::remove_all(dir);
  setRates(b.physics_steps, best, &b);
  return b;
}

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  const double rank = std::ceil(q * static_cast<double>(samples.size()));
  const size_t i = static_cast<size_t>(std::clamp(rank, 1.0, static_cast<double>(samples.size()))) - 1;
  return samples[i];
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
