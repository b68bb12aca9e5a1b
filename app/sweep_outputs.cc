#include "app/sweep_outputs.h"

#include <exception>
#include <filesystem>

#include "render/path_plot.h"
#include "render/run_plots.h"
#include "sweep/sweep_runner.h"

namespace vmsim::app {
namespace fs = std::filesystem;

bool hasTaskMetrics(const SweepTable& table) {
  for (const std::string& c : runMetricColumns(table)) {
    if (c.rfind("task_", 0) == 0) return true;
  }
  return false;
}

std::string drawSweepPlots(const SweepTable& table, const std::string& rank_by, const std::vector<std::string>& roots,
                           const std::string& out_dir, std::size_t max_curves, bool log_y) {
  std::vector<std::pair<std::string, std::string>> logs, dirs;
  std::size_t missing = 0;
  for (std::size_t r : plotRows(table, rank_by, max_curves)) {
    const std::size_t index = table.rowIndex(r);
    std::string found;
    for (const std::string& root : roots) {
      const std::string dir = sweepRunDir((fs::path(root) / "runs").string(), index);
      if (fs::is_regular_file(fs::path(dir) / "log.csv")) {
        found = dir;
        break;
      }
    }
    if (found.empty()) {
      ++missing;
      continue;
    }
    std::string label = "#" + table.text(r, "index") + " " + table.text(r, "label");
    if (table.text(r, "status") != "ok") label += " [" + table.text(r, "status") + "]";
    logs.emplace_back(label, (fs::path(found) / "log.csv").string());
    dirs.emplace_back(label, found);
  }
  if (missing > 0) {
    return std::to_string(missing) + " of the runs to plot have no log (runs/<index>/log.csv); run with --keep-logs";
  }
  if (logs.empty()) return "no runs to plot";
  render::PlotOptions o;
  o.log_y = log_y;
  o.width = 1200;  // room for the legend of up to --plot-max labelled runs
  o.height = 700;
  render::writeErrorOverlayPlot(logs, (fs::path(out_dir) / "error_norm.png").string(), o);
  render::writePathOverlayPlot(dirs, (fs::path(out_dir) / "path.png").string(), o);
  if (hasTaskMetrics(table)) render::writeTasksOverlayPlot(dirs, (fs::path(out_dir) / "tasks.png").string(), o);
  return "";
}

SweepPlotsDrawn drawSweepPlotsAfterRuns(const SweepTable& table, const std::string& rank_by, const std::string& out_dir,
                                        std::size_t max_curves, bool log_y, std::ostream& err) {
  SweepPlotsDrawn d;
  if (table.rows.empty()) return d;
  try {
    d.not_drawn = drawSweepPlots(table, rank_by, {out_dir}, out_dir, max_curves, log_y);
  } catch (const std::exception& e) {
    err << "vmsim sweep: error: error_norm.png, path.png not written: " << e.what() << "\n";
    d.failed = true;
  }
  if (!d.not_drawn.empty()) err << "vmsim sweep: error_norm.png, path.png not drawn: " << d.not_drawn << "\n";
  return d;
}

void removePlotOnlyRunLogs(const SweepOutcome& outcome) {
  if (outcome.runs_dir.empty() || outcome.cancelled) return;
  std::error_code ec;
  fs::remove_all(outcome.runs_dir, ec);
}

}  // namespace vmsim::app
