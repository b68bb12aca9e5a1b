// The text `vmsim sweep` prints: a run's problem as it finishes (stderr), the summary after
// the sweep (stdout), and the notes on failed and cancelled runs (stderr).
#pragma once

#include <cstddef>
#include <map>
#include <ostream>
#include <string>

#include "sweep/sweep.h"

namespace vmsim::app {

// The number of runs by status: the recorded ones (the resumed included) by their status,
// and "not started" for those a cancel kept from starting.
using SweepStatusCounts = std::map<std::string, std::size_t>;
SweepStatusCounts sweepStatusCounts(const SweepOutcome& outcome);

// "vmsim sweep: run I (LABEL): STATUS: REASON" for a run that ended neither ok nor cancelled
// (nothing for the others); clear_line: first clear the line of the progress bar.
void printRunProblem(std::ostream& err, const SweepRunRecord& run, const std::string& label, bool clear_line);

// What the summary lists as written into out_dir besides results.csv, report.md, sweep.json
// and timing.csv.
struct SweepFilesWritten {
  std::string out_dir;
  bool plots = false;     // error_norm.png/.pdf, path.png/.pdf
  bool run_logs = false;  // runs/<index>/ (--keep-logs)
};

// "sweep NAME: R of S runs (shard ...) (... resumed) on J threads in T s (... runs/s): counts",
// then the best run when it is ok, then the files written.
void printSweepReport(std::ostream& out, const SweepSpec& spec, const Shard& shard, const SweepOutcome& outcome,
                      const SweepStatusCounts& by_status, const SweepFilesWritten& files);

// Failed runs of a sweep that was not cancelled: how to rerun them; a cancelled sweep: how
// many runs were recorded, and how to run the rest.
void printSweepNotes(std::ostream& err, const SweepOutcome& outcome, const SweepStatusCounts& by_status,
                     const std::string& out_dir);

}  // namespace vmsim::app
