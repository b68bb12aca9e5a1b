// The closed loop against bare mj_step, on the same model compiled once (sim/model/model_cache.h),
// over the same number of physics steps from the same initial state (measured, never
// asserted in tests):
//   bare:        mj_step alone, zero control; gravity off where the run's low-level loop
//                compensates it (a fixed-base arm with low_level.gravity_compensation), so
//                that the bare arm does not fall into contacts and limits the run never sees;
//   closed loop: runExperiment (target, controller, low-level loops, physics, metrics), with
//                no files, and with log.csv written every tick (output.log_every = 1) into
//                a directory without one (the previous repeat's removed before, untimed),
//                timed from the run's first tick to its end (log.csv's last row written), as
//                bare is timed after its plant is built; and the whole runExperiment call,
//                its set-up included (the plant's model copy and mjData, the controller,
//                log.csv's writer), separately;
// each best of `repeats`, the three interleaved, as physics steps per wall second. In
// kinematic mode there is no mj_step: the loop figures are control ticks.
// Peak RSS of whole runs (10 s and 1000 s of simulation, log on) is measured in child
// processes, so earlier measurements do not set the peak.
#pragma once

#include <vector>

#include "core/config/config.h"

namespace vmsim {

struct LoopBench {
  long physics_steps = 0;  // per measurement
  double bare_steps_per_s = 0;
  double loop_steps_per_s = 0;    // no log
  double logged_steps_per_s = 0;  // log.csv every tick
  // The whole runExperiment call, set-up included, and that set-up's share [ms] (best run
  // less best loop).
  double run_steps_per_s = 0, logged_run_steps_per_s = 0;
  double setup_ms = 0, logged_setup_ms = 0;
  double loop_ratio() const { return bare_steps_per_s > 0 ? loop_steps_per_s / bare_steps_per_s : 0; }
  double logged_ratio() const { return bare_steps_per_s > 0 ? logged_steps_per_s / bare_steps_per_s : 0; }
  double run_ratio() const { return bare_steps_per_s > 0 ? run_steps_per_s / bare_steps_per_s : 0; }
  double logged_run_ratio() const { return bare_steps_per_s > 0 ? logged_run_steps_per_s / bare_steps_per_s : 0; }
  // Dynamic mode: bare mj_step replayed the closed loop's own physics steps (their recorded
  // inputs, sim/step_input_recorder.h); replay_deviation = max |qpos| difference of the
  // replay's final state from the run's (0 up to rounding when the replay is faithful).
  bool replayed = false;
  double replay_deviation = 0;
  // Every repeat's loop time [s], without and with log.csv, in the order measured.
  std::vector<double> loop_seconds, logged_loop_seconds;
};

// The q-quantile (0..1, nearest rank) of `samples`; 0 when empty.
double quantile(std::vector<double> samples, double q);

LoopBench benchmarkLoop(const Config& config, int repeats);

// Peak resident set size [KiB] of one run of `config` lasting `duration` s with log.csv
// written (to a temporary directory), in a child process. -1 if it could not be measured.
long runPeakRssKib(const Config& config, double duration);

}  // namespace vmsim
