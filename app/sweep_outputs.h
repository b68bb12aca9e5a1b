// The app-side outputs of a sweep that need render/: the overlay figures of the runs' error
// norms (error_norm.png/.pdf), end-effector paths (path.png/.pdf) and, for a stack sweep, task
// errors (tasks.png/.pdf) from their run directories, and the run logs written only for them.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "sweep/sweep.h"
#include "sweep/sweep_results.h"

namespace vmsim::app {

// Whether the table has task metrics (task_<name>_...): a sweep whose stack has more than one level.
bool hasTaskMetrics(const SweepTable& table);

// Draws pos_err vs t and the paths of plotRows(table, rank_by, max_curves) into
// out_dir/error_norm.png and out_dir/path.png, and with task metrics each task's error into
// out_dir/tasks.png (render::writeTasksOverlayPlot; each with its vector copy), reading each run
// from the first of <roots>/runs/<index>/ that holds a log.csv; log_y: logarithmic error axis.
// Returns "" on success, else why it was not drawn (e.g. missing logs); throws
// std::runtime_error if gnuplot fails.
std::string drawSweepPlots(const SweepTable& table, const std::string& rank_by, const std::vector<std::string>& roots,
                           const std::string& out_dir, std::size_t max_curves, bool log_y = false);

// The figures `vmsim sweep` draws after its runs.
struct SweepPlotsDrawn {
  bool failed = false;    // gnuplot failed (the sweep exits 1)
  std::string not_drawn;  // why they were not drawn (drawSweepPlots' reason), else ""
  // What the summary lists as written: neither failed nor not drawn (also when the table had
  // no rows, so that nothing was plotted).
  bool listed() const { return !failed && not_drawn.empty(); }
};

// drawSweepPlots of the sweep's own runs (out_dir/runs/) into out_dir when the table has rows,
// saying on `err` why the figures were not written or not drawn.
SweepPlotsDrawn drawSweepPlotsAfterRuns(const SweepTable& table, const std::string& rank_by, const std::string& out_dir,
                                        std::size_t max_curves, bool log_y, std::ostream& err);

// Removes the run logs (outcome.runs_dir) that were written only to draw the figures, unless
// the sweep was cancelled (kept for the plot of --resume).
void removePlotOnlyRunLogs(const SweepOutcome& outcome);

}  // namespace vmsim::app
