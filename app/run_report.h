// The short human summary printed after a run.
#pragma once

#include <ostream>
#include <string>

#include "core/config/config.h"
#include "sim/experiment.h"

namespace vmsim::app {

void printRunReport(std::ostream& out, const Config& config, const RunResult& r, const std::string& out_dir);

}  // namespace vmsim::app
