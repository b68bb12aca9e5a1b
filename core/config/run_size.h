// The run-size preflight: how much work and output a config asks for, estimated before any
// of it is done, so a typo such as `sim.timestep: 1e-9` is refused in milliseconds instead of
// running for days and filling the disk (docs/reliability.md, "Limits").
//   control ticks = round(duration / (timestep * control_every)) + 1   (t = 0 .. duration)
//   physics steps = (control ticks - 1) * control_every                 (simulated time / timestep)
//   log rows      = floor((control ticks - 1) / log_every) + 1
//   log bytes    <= (log rows + 1) * columns * 25  (a double in shortest round-trip form is at
//                   most 24 characters, plus its separator; the +1 is the header)
// Computed in double precision, so no count can overflow whatever the values.
#pragma once

#include <string>

#include "core/config/config.h"

namespace vmsim {

struct RunSize {
  double control_ticks = 0;
  double physics_steps = 0;
  double log_rows = 0;
  double log_bytes = 0;  // upper bound [bytes]
};

// The documented limits; a run above either is refused unless --allow-large.
constexpr double kLargeRunPhysicsSteps = 1e8;
constexpr double kLargeRunLogBytes = 4.0 * 1024 * 1024 * 1024;  // 4 GiB

// `log_columns`: columns of log.csv for this config's plant (0 = no log is written).
RunSize estimateRunSize(const SimConfig& sim, int log_every, int log_columns);

// Throws ConfigError (exit 2) when the run is over a limit: the message gives the estimate,
// the limit, and each key that sets it with its file:line (or --set). No-op with allow_large.
void checkRunSize(const Config& config, int log_columns, bool allow_large);

}  // namespace vmsim
