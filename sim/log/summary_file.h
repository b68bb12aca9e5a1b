// summary.json read back (vmsim replay and export): how the run ended and how many control
// ticks it ran, checked as strictly as a config, since a wrong value would make a replay
// render a run that never happened.
#pragma once

#include <string>

#include "sim/experiment.h"

namespace vmsim {

struct SummaryFile {
  bool present = false;  // the file exists
  RunStatus status = RunStatus::Ok;
  std::string reason;
  long control_ticks = -1;  // -1: not given
};

// Reads `path`; a missing file is `present` false. Throws ConfigError naming the file (and the
// line:column where there is one) when it is not a regular file of at most 64 MiB, not JSON,
// not an object, or when `status` (ok | diverged | cancelled, required), `reason` (a text) or
// `control_ticks` (a whole number >= 0) is not what vmsim writes.
SummaryFile readSummaryFile(const std::string& path);

}  // namespace vmsim
