#include "app/sweep_report.h"

#include <iomanip>
#include <vector>

#include "app/sweep_outputs.h"

namespace vmsim::app {

SweepStatusCounts sweepStatusCounts(const SweepOutcome& outcome) {
  SweepStatusCounts by_status;
  for (std::size_t r = 0; r < outcome.table.rows.size(); ++r)
    by_status[outcome.table.text(r, "status")]++;  // resumed too
  for (const SweepRunRecord& r : outcome.records) {
    if (!r.started()) by_status["not started"]++;
  }
  return by_status;
}

void printRunProblem(std::ostream& err, const SweepRunRecord& run, const std::string& label, bool clear_line) {
  if (run.status == "ok" || run.status == "cancelled") return;
  err << (clear_line ? "\r\x1b[K" : "") << "vmsim sweep: run " << run.index << " (" << label << "): " << run.status
      << ": " << run.reason << "\n";
}

namespace {

// The first line: the runs, threads, wall time [s] and rate [runs/s] of those run now (not
// the resumed ones), and the counts by status.
void printRunCounts(std::ostream& out, const SweepSpec& spec, const Shard& shard, const SweepOutcome& outcome,
                    const SweepStatusCounts& by_status) {
  out << "sweep " << spec.name << ": " << outcome.info.runs_recorded << " of " << outcome.info.runs_selected << " runs";
  if (shard.count > 1) out << " (shard " << shard.text() << " of " << spec.runs.size() << ")";
  if (outcome.resumed > 0) out << " (" << outcome.resumed << " resumed from progress.csv)";
  const double rate = outcome.wall_time > 0
                          ? static_cast<double>(outcome.info.runs_recorded - outcome.resumed) / outcome.wall_time
                          : 0.0;
  out << " on " << outcome.jobs << (outcome.jobs == 1 ? " thread" : " threads") << " in " << std::fixed
      << std::setprecision(2) << outcome.wall_time << " s (" << std::setprecision(1) << rate << " runs/s):";
  bool first = true;
  for (const auto& [status, n] : by_status) {
    out << (first ? " " : ", ") << n << " " << status;
    first = false;
  }
  out << "\n";
}

}  // namespace

void printSweepReport(std::ostream& out, const SweepSpec& spec, const Shard& shard, const SweepOutcome& outcome,
                      const SweepStatusCounts& by_status, const SweepFilesWritten& files) {
  printRunCounts(out, spec, shard, outcome, by_status);
  const SweepTable& t = outcome.table;
  const std::vector<std::size_t> ranked = rankRows(t, spec.rank_by);
  if (!ranked.empty() && t.text(ranked[0], "status") == "ok") {
    out << "  best: run " << t.text(ranked[0], "index") << " (" << t.text(ranked[0], "label") << "): " << spec.rank_by
        << " = " << t.text(ranked[0], spec.rank_by) << "\n";
  }
  out << "  wrote " << files.out_dir << "/results.csv, report.md, sweep.json, timing.csv"
      << (files.plots ? ", error_norm.png/.pdf, path.png/.pdf" : "")
      << (files.plots && hasTaskMetrics(t) ? ", tasks.png/.pdf" : "") << (files.run_logs ? ", runs/<index>/" : "")
      << "\n";
}

void printSweepNotes(std::ostream& err, const SweepOutcome& outcome, const SweepStatusCounts& by_status,
                     const std::string& out_dir) {
  const auto failed = by_status.find("failed");
  if (!outcome.cancelled && failed != by_status.end()) {
    err << "vmsim sweep: " << failed->second << " runs failed; once their cause is fixed (a full disk?), "
        << "rerun with --resume to run only them again\n";
  }
  if (outcome.cancelled) {
    err << "vmsim sweep: cancelled: " << outcome.info.runs_recorded << " of " << outcome.info.runs_selected
        << " runs recorded in " << out_dir << "/results.csv; rerun with --resume to run the rest\n";
  }
}

}  // namespace vmsim::app
