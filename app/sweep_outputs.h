// The app-side outputs of a sweep that need render/: the overlay figures of the runs' error
// norms (error_norm.png/.pdf) and end-effector paths (path.png/.pdf) from their run directories.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sweep/sweep_results.h"

namespace vmsim::app {

// Draws pos_err vs t and the paths of plotRows(table, rank_by, max_curves) into
// out_dir/error_norm.png and out_dir/path.png (each with its vector copy), reading each run
// from the first of <roots>/runs/<index>/ that holds a log.csv; log_y: logarithmic error axis.
// Returns "" on success, else why it was not drawn (e.g. missing logs); throws
// std::runtime_error if gnuplot fails.
std::string drawSweepPlots(const SweepTable& table, const std::string& rank_by,
                           const std::vector<std::string>& roots, const std::string& out_dir,
                           std::size_t max_curves, bool log_y = false);

}  // namespace vmsim::app
