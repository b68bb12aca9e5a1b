// The app-side outputs of a sweep that need render/: the overlay plot of the runs' error
// norms (error_norm.png) from their per-run log.csv files.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sweep/sweep_results.h"

namespace vmsim::app {

// Draws pos_err vs t of plotRows(table, rank_by, max_curves) into out_png, reading each run's
// log from the first of <roots>/runs/<index>/log.csv that exists; log_y: logarithmic error axis.
// Returns "" on success, else why it was not drawn (e.g. missing logs); throws
// std::runtime_error if gnuplot fails.
std::string drawSweepErrorPlot(const SweepTable& table, const std::string& rank_by,
                               const std::vector<std::string>& roots, const std::string& out_png,
                               std::size_t max_curves, bool log_y = false);

}  // namespace vmsim::app
