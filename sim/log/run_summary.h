// summary.json: what a run did, in a stable key order (NaN -> null). The keys and their units
// are listed in the README ("summary.json").
#pragma once

#include <string>

#include "core/config/config.h"
#include "sim/experiment.h"

namespace vmsim {

// summary.json text for a result.
std::string summaryJson(const Config& config, const RunResult& result);

}  // namespace vmsim
