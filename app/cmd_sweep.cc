#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>

#include <unistd.h>

#include "app/commands.h"
#include "app/interrupt_guard.h"
#include "app/sweep_outputs.h"
#include "core/io/number_format.h"
#include "render/progress_bar.h"
#include "sweep/sweep.h"

namespace vmsim::app {

CommandRunner addSweepCommand(CLI::App& app) {
  struct Args {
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
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a parameter sweep (a base config plus a grid or list of overrides) on worker threads: writes "
               "OUT/results.csv, OUT/report.md (ranked), OUT/error_norm.png and path.png (all runs' error norms and "
               "end-effector paths, each with a PDF copy), OUT/sweep.json, OUT/timing.csv. Exit 0 when every selected run was recorded (whatever its status), 130 on Ctrl-C.");
  cmd->add_option("sweep", a->sweep, "Sweep file (YAML; see docs/sweep.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Output directory (default: out/sweeps/<sweep name>)");
  cmd->add_option("-j,--jobs", a->jobs, "Worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  cmd->add_option("--shard", a->shard, "Run only shard I of N (runs with index mod N == I, 0 <= I < N); combine with `vmsim merge`");
  addSetOption(cmd, &a->sets, "Override a config key for every run, e.g. --set sim.duration=2 (repeatable; not a swept key)");
  cmd->add_flag("--keep-logs", a->keep_logs, "Keep each run's log.csv and summary.json in OUT/runs/<index>/ (needed to plot after merge)");
  cmd->add_flag("--no-plot", a->no_plot, "Do not draw error_norm.png and path.png (and write no per-run logs unless --keep-logs)");
  cmd->add_flag("--log-y", a->log_y, "Logarithmic y axis for the error plot (error_norm.png)");
  cmd->add_option("--plot-max", a->plot_max, "At most this many curves in error_norm.png (the best ranked when there are more runs)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_flag("--strict", a->strict, "Exit 1 when any run is not ok (diverged or failed)");
  cmd->add_flag("--resume", a->resume, "Continue a sweep that was interrupted or killed: keep the runs OUT/progress.csv "
                                      "holds and run the others (same sweep file, --set and --shard)");
  addAllowLargeFlag(cmd, &a->allow_large);
  cmd->add_flag("-q,--quiet", a->quiet, "Print only problems");
  return [a] {
    return guarded("sweep", [a] {
      const SweepSpec spec = loadSweepFile(a->sweep, a->sets);
      SweepSettings s;
      s.out_dir = a->out.empty() ? (std::filesystem::path("out/sweeps") / spec.name).string() : a->out;
      s.jobs = a->jobs;
      if (!a->shard.empty()) s.shard = parseShard(a->shard);
      const bool plot = !a->no_plot;
      s.write_logs = plot || a->keep_logs;
      s.link_plot = plot;
      s.resume = a->resume;
      s.allow_large = a->allow_large;
      InterruptGuard interrupt(
          "\nvmsim sweep: interrupted; stopping the running runs and writing the finished ones (Ctrl-C again to abort)\n");
      s.cancel = interrupt.flag();
      std::size_t selected = 0;
      for (const SweepRun& r : spec.runs) selected += s.shard.contains(r.index) ? 1 : 0;
      render::ProgressBar bar(static_cast<long>(selected), "sweep " + spec.name, a->quiet ? -1 : 2);  // -1: off
      s.on_run_done = [&bar, &spec](const SweepRunRecord& r, std::size_t done, std::size_t) {
        if (r.status != "ok" && r.status != "cancelled") {  // problems are printed even with -q
          std::cerr << (bar.enabled() ? "\r\x1b[K" : "") << "vmsim sweep: run " << r.index << " (" << spec.runs[r.index].label
                    << "): " << r.status << ": " << r.reason << "\n";
        }
        bar.update(static_cast<long>(done));
      };
      const SweepOutcome out = runSweep(spec, s);
      bar.finish();

      int code = kExitOk;
      std::string plot_note;
      if (plot && !out.table.rows.empty()) {
        try {
          plot_note = drawSweepPlots(out.table, spec.rank_by, {s.out_dir}, s.out_dir, a->plot_max, a->log_y);
        } catch (const std::exception& e) {
          std::cerr << "vmsim sweep: error: error_norm.png, path.png not written: " << e.what() << "\n";
          code = kExitRunFailed;
        }
        if (!plot_note.empty()) std::cerr << "vmsim sweep: error_norm.png, path.png not drawn: " << plot_note << "\n";
      }
      if (!out.runs_dir.empty() && !a->keep_logs && !out.cancelled) {  // cancelled: kept for --resume's plot
        std::error_code ec;
        std::filesystem::remove_all(out.runs_dir, ec);
      }

      std::map<std::string, std::size_t> by_status;
      for (std::size_t r = 0; r < out.table.rows.size(); ++r) by_status[out.table.text(r, "status")]++;  // resumed too
      for (const SweepRunRecord& r : out.records) {
        if (!r.started()) by_status["not started"]++;
      }
      if (!a->quiet) {
        std::cout << "sweep " << spec.name << ": " << out.info.runs_recorded << " of " << out.info.runs_selected << " runs";
        if (s.shard.count > 1) std::cout << " (shard " << s.shard.text() << " of " << spec.runs.size() << ")";
        if (out.resumed > 0) std::cout << " (" << out.resumed << " resumed from progress.csv)";
        std::cout << " on " << out.jobs << (out.jobs == 1 ? " thread" : " threads") << " in " << std::fixed << std::setprecision(2)
                  << out.wall_time << " s (" << std::setprecision(1)
                  << (out.wall_time > 0 ? static_cast<double>(out.info.runs_recorded - out.resumed) / out.wall_time : 0.0)
                  << " runs/s):";
        bool first = true;
        for (const auto& [status, n] : by_status) {
          std::cout << (first ? " " : ", ") << n << " " << status;
          first = false;
        }
        std::cout << "\n";
        const std::vector<std::size_t> ranked = rankRows(out.table, spec.rank_by);
        if (!ranked.empty() && out.table.text(ranked[0], "status") == "ok") {
          std::cout << "  best: run " << out.table.text(ranked[0], "index") << " (" << out.table.text(ranked[0], "label")
                    << "): " << spec.rank_by << " = " << out.table.text(ranked[0], spec.rank_by) << "\n";
        }
        std::cout << "  wrote " << s.out_dir << "/results.csv, report.md, sweep.json, timing.csv"
                  << (plot && plot_note.empty() && code == kExitOk ? ", error_norm.png/.pdf, path.png/.pdf" : "")
                  << (a->keep_logs ? ", runs/<index>/" : "") << "\n";
      }
      if (!out.cancelled && by_status.count("failed") > 0) {
        std::cerr << "vmsim sweep: " << by_status["failed"] << " runs failed; once their cause is fixed (a full disk?), "
                  << "rerun with --resume to run only them again\n";
      }
      if (out.cancelled) {
        std::cerr << "vmsim sweep: cancelled: " << out.info.runs_recorded << " of " << out.info.runs_selected
                  << " runs recorded in " << s.out_dir << "/results.csv; rerun with --resume to run the rest\n";
        return static_cast<int>(kExitInterrupted);
      }
      if (a->strict) {
        for (const SweepRunRecord& r : out.records) {
          if (r.status != "ok") return static_cast<int>(kExitRunFailed);
        }
      }
      return code;
    });
  };
}

}  // namespace vmsim::app
