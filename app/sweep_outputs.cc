#include <filesystem>

#include "app/sweep_outputs.h"
#include "render/plots.h"
#include "sweep/sweep_runner.h"

namespace vmsim::app {
namespace fs = std::filesystem;

std::string drawSweepErrorPlot(const SweepTable& table, const std::string& rank_by, const std::vector<std::string>& roots,
                               const std::string& out_png, std::size_t max_curves, bool log_y) {
  std::vector<std::pair<std::string, std::string>> runs;
  std::size_t missing = 0;
  for (std::size_t r : plotRows(table, rank_by, max_curves)) {
    const std::size_t index = table.rowIndex(r);
    std::string found;
    for (const std::string& root : roots) {
      const std::string log = (fs::path(sweepRunDir((fs::path(root) / "runs").string(), index)) / "log.csv").string();
      if (fs::is_regular_file(log)) {
        found = log;
        break;
      }
    }
    if (found.empty()) {
      ++missing;
      continue;
    }
    std::string label = "#" + table.text(r, "index") + " " + table.text(r, "label");
    if (table.text(r, "status") != "ok") label += " [" + table.text(r, "status") + "]";
    runs.emplace_back(label, found);
  }
  if (missing > 0) {
    return std::to_string(missing) + " of the runs to plot have no log (runs/<index>/log.csv); run with --keep-logs";
  }
  if (runs.empty()) return "no runs to plot";
  render::PlotOptions o;
  o.log_error = log_y;
  render::writeErrorOverlayPlot(runs, out_png, o);
  return "";
}

}  // namespace vmsim::app
