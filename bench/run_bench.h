// Speed figures for one config (measured, never asserted in tests):
//   bare mj_step steps/s on the same model, closed-loop control ticks/s of the full
//   experiment loop (no files written), and the per-tick controller cost (Jacobian + solve).
#pragma once

#include "core/config.h"

namespace vmsim {

struct BenchFigures {
  double bare_steps_per_s = 0;        // mj_step alone, zero control
  double loop_ticks_per_s = 0;        // control ticks of runExperiment per wall second
  double loop_sim_speed = 0;          // simulated seconds per wall second
  double jacobian_us = 0;             // mj_jacSite + column selection, per tick [us]
  double controller_us = 0;           // error + law + solver + limits, per tick [us]
  long loop_ticks = 0;
  int control_every = 0;
};

BenchFigures benchmarkConfig(const Config& config, double min_seconds);

}  // namespace vmsim
