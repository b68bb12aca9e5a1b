#include <cstddef>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/interrupt_guard.h"
#include "app/sweep_outputs.h"
#include "app/sweep_report.h"
#include "render/progress_bar.h"
#include "sweep/sweep.h"

namespace vmsim::app {
namespace {

struct SweepArgs {
  std::string sweep;
  std::string out;
  int jobs = 0;
  std::string shard;
  std::vector<std::string> sets;
  bool keep_logs = false;
  bool no_plot = false;
  bool log_y = false;
  std::size_t plot_max = 20;
  bool strict = false;
  bool quiet = false;
  bool resume = false;
  bool allow_large = false;
};

// runSweep's settings from the command line (but for cancel and on_run_done).
SweepSettings sweepSettings(const SweepArgs& a, const SweepSpec& spec) {
  SweepSettings s;
  s.out_dir = a.out.empty() ? (std::filesystem::path("out/sweeps") / spec.name).string() : a.out;
  s.jobs = a.jobs;
  if (!a.shard.empty()) s.shard = parseShard(a.shard);
  const bool plot = !a.no_plot;
  s.write_logs = plot || a.keep_logs;  // the figures are drawn from the run logs
  s.link_plot = plot;
  s.resume = a.resume;
  s.allow_large = a.allow_large;
  return s;
}

// The runs of the shard (the progress bar's total).
std::size_t selectedRunCount(const SweepSpec& spec, const Shard& shard) {
  std::size_t selected = 0;
  for (const SweepRun& r : spec.runs) selected += shard.contains(r.index) ? 1 : 0;
  return selected;
}

// 130 when interrupted (even after the last run: the signal is never dropped); 1 when a run
// failed (its outputs could not be written), with --strict when a run is not ok, or when the
// figures failed; else 0 (diverged runs are results).
int sweepExitCode(const SweepOutcome& out, bool strict, const SweepPlotsDrawn& plots, bool interrupted) {
  if (out.cancelled || interrupted) return kExitInterrupted;
  for (const SweepRunRecord& r : out.records) {
    if (r.status == "failed" || (strict && r.status != "ok")) return kExitRunFailed;
  }
  return plots.failed ? kExitRunFailed : kExitOk;
}

int runSweepCommand(const SweepArgs& a) {
  const SweepSpec spec = loadSweepFile(a.sweep, a.sets);
  SweepSettings s = sweepSettings(a, spec);
  InterruptGuard interrupt(
      "\nvmsim sweep: interrupted; stopping the running runs and writing the finished ones (Ctrl-C again to abort)\n");
  s.cancel = interrupt.flag();
  render::ProgressBar bar(static_cast<long>(selectedRunCount(spec, s.shard)), "sweep " + spec.name,
                          a.quiet ? -1 : 2);  // -1: off
  s.on_run_done = [&bar, &spec](const SweepRunRecord& r, std::size_t done, std::size_t) {
    printRunProblem(std::cerr, r, spec.runs[r.index].label, bar.enabled());  // problems are printed even with -q
    bar.update(static_cast<long>(done));
  };
  const SweepOutcome out = runSweep(spec, s);
  bar.finish();

  SweepPlotsDrawn plots;
  if (!a.no_plot) plots = drawSweepPlotsAfterRuns(out.table, spec.rank_by, s.out_dir, a.plot_max, a.log_y, std::cerr);
  if (!a.keep_logs) removePlotOnlyRunLogs(out);
  const SweepStatusCounts by_status = sweepStatusCounts(out);
  if (!a.quiet) {
    printSweepReport(std::cout, spec, s.shard, out, by_status, {s.out_dir, !a.no_plot && plots.listed(), a.keep_logs});
  }
  printSweepNotes(std::cerr, out, by_status, s.out_dir);
  const bool late_signal = !out.cancelled && interrupt.interrupted();
  if (late_signal) std::cerr << "vmsim sweep: interrupted after its runs had finished; the outputs are whole\n";
  return sweepExitCode(out, a.strict, plots, late_signal);
}

}  // namespace

CommandRunner addSweepCommand(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a parameter sweep (a base config plus a grid or list of overrides) on worker threads: writes "
      "OUT/results.csv, OUT/report.md (ranked), OUT/error_norm.png and path.png (all runs' error norms and "
      "end-effector paths, each with a PDF copy; for a stack sweep also tasks.png), OUT/sweep.json, OUT/timing.csv. "
      "Exit 0 when every selected run was "
      "recorded ok or diverged, 1 when a run failed (its outputs could not be written), 130 on Ctrl-C.");
  cmd->add_option("sweep", a->sweep, "Sweep file (YAML; see docs/sweep.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Output directory (default: out/sweeps/<sweep name>)");
  cmd->add_option("-j,--jobs", a->jobs, "Worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  cmd->add_option("--shard", a->shard,
                  "Run only shard I of N (runs with index mod N == I, 0 <= I < N); combine with `vmsim merge`");
  addSetOption(cmd, &a->sets,
               "Override a config key for every run, e.g. --set sim.duration=2 (repeatable; not a swept key)");
  cmd->add_flag("--keep-logs", a->keep_logs,
                "Keep each run's log.csv and summary.json in OUT/runs/<index>/ (needed to plot after merge)");
  cmd->add_flag("--no-plot", a->no_plot,
                "Do not draw error_norm.png and path.png (and write no per-run logs unless --keep-logs)");
  cmd->add_flag("--log-y", a->log_y, "Logarithmic y axis for the error plot (error_norm.png)");
  cmd->add_option("--plot-max", a->plot_max,
                  "At most this many curves in error_norm.png (the best ranked when there are more runs)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--strict", a->strict, "Exit 1 when any run is not ok (diverged too; a failed run is exit 1 anyway)");
  cmd->add_flag("--resume", a->resume,
                "Continue a sweep that was interrupted or killed: keep the runs OUT/progress.csv "
                "holds and run the others (same sweep file, --set and --shard)");
  addAllowLargeFlag(cmd, &a->allow_large);
  cmd->add_flag("-q,--quiet", a->quiet, "Print only problems");
  return [a] { return guarded("sweep", [a] { return runSweepCommand(*a); }); };
}

}  // namespace vmsim::app
