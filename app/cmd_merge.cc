#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/sweep_outputs.h"
#include "core/io/output_lock.h"
#include "sweep/sweep.h"
#include "sweep/sweep_merge.h"

namespace vmsim::app {
namespace fs = std::filesystem;

CommandRunner addMergeCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out = "out/sweeps/merged";
    bool no_plot = false;
    bool log_y = false;
    std::size_t plot_max = 20;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine the output directories of `vmsim sweep --shard I/N` runs into the results of the whole sweep "
      "(results.csv, report.md, sweep.json byte-identical to an unsharded run; error_norm.png and path.png, each "
      "with a PDF copy, when the shards kept their logs with --keep-logs). Exit 1 when runs are missing, failed or "
      "cancelled.");
  cmd->add_option("dirs", a->dirs, "Shard output directories (each with sweep.json and results.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-plot", a->no_plot, "Do not draw error_norm.png and path.png");
  cmd->add_flag("--log-y", a->log_y, "Logarithmic y axis for the error plot (error_norm.png)");
  cmd->add_option("--plot-max", a->plot_max, "At most this many runs in error_norm.png and path.png")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  return [a] {
    return guarded("merge", [a] {
      const SweepMerge m = mergeSweepDirs(a->dirs);
      const OutputLock lock(a->out);  // a second vmsim on the same --out is refused (exit 2)
      writeSweepOutputs(a->out, m.table, m.info, !a->no_plot);
      std::string note = a->no_plot || m.table.rows.empty() ? "off" : "";
      if (!a->no_plot && !m.table.rows.empty()) {
        note = drawSweepPlots(m.table, m.info.rank_by, a->dirs, a->out, a->plot_max, a->log_y);
        if (!note.empty()) std::cerr << "vmsim merge: error_norm.png, path.png not drawn: " << note << "\n";
      }
      std::cout << "merge " << m.info.name << ": " << m.table.rows.size() << " of " << m.info.total_runs
                << " runs from " << a->dirs.size() << " directories; wrote " << a->out
                << "/results.csv, report.md, sweep.json" << (note.empty() ? ", error_norm.png/.pdf, path.png/.pdf" : "")
                << (note.empty() && hasTaskMetrics(m.table) ? ", tasks.png/.pdf" : "") << "\n";
      int code = kExitOk;
      if (!m.missing.empty()) {
        std::cerr << "vmsim merge: incomplete: " << m.missing.size() << " runs missing:";
        for (std::size_t i = 0; i < m.missing.size() && i < 20; ++i) std::cerr << " " << m.missing[i];
        std::cerr << (m.missing.size() > 20 ? " ..." : "") << " (rerun their shards)\n";
        code = kExitRunFailed;
      }
      if (m.failed > 0) {
        std::cerr
            << "vmsim merge: " << m.failed
            << " runs failed (status 'failed': their outputs were not written); rerun their shards with --resume\n";
        code = kExitRunFailed;
      }
      if (m.cancelled > 0) {
        std::cerr << "vmsim merge: " << m.cancelled
                  << " runs were cancelled (status 'cancelled'); rerun their shards\n";
        code = kExitRunFailed;
      }
      return code;
    });
  };
}

}  // namespace vmsim::app
