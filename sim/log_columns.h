// A block of log.csv columns: the names (fixed at the start of a run) and the function that
// writes one value per name for a logged tick. The run log (sim/run_log.h) concatenates the
// blocks; a vehicle supplies its own (Vehicle::logColumns). To add columns, see
// docs/architecture.md ("Adding a log column").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/tick_record.h"

namespace vmsim {

struct LogColumns {
  std::vector<std::string> names;
  // Writes names.size() values to out[0 .. names.size()-1]; must not allocate.
  std::function<void(const TickRecord& tick, double* out)> fill;
};

}  // namespace vmsim
