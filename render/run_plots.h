// The figures of a run and of a sweep, read from the runs' log.csv (columns by name) and,
// where present, summary.json (units of the columns, the task, the arm's workspace):
//   error_norm      position error |p_d - p| [m] (and, pose task, orientation error [rad] in
//                   its own panel) against time
//   velocities      the commanded zeta_i against time, one panel per unit (rad/s, m/s)
//   manipulability  sqrt(det J J^T) and sigma_min(J) against time, one panel each
//   path            see render/path_plot.h
// Each as NAME.png plus its vector copy NAME.pdf (or .svg), see render/plots.h.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "render/plots.h"

namespace vmsim::render {

// The file stems writeRunPlots writes, in order.
const std::vector<std::string>& runPlotNames();

// The figures of runPlotNames(), in that order, built from <run_dir>/log.csv and summary.json.
std::vector<std::pair<std::string, Figure>> runFigures(const std::string& run_dir, const PlotOptions& options = {});

// Reads <run_dir>/log.csv (t, pos_err, ori_err, zeta_*, manipulability, sigma_min,
// target_*, ee_*) and writes the run figures into run_dir. Throws std::runtime_error naming
// the file and the missing column.
void writeRunPlots(const std::string& run_dir, const PlotOptions& options = {});

// pos_err vs t of several runs in one figure: runs = {(legend label, path of log.csv), ...}.
void writeErrorOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                           const PlotOptions& options = {});

// The unit of a log column: from <run_dir>/summary.json's "columns" when it lists the name,
// else from the naming scheme (zeta_ of a vehicle's linear DOFs: m/s; other zeta_: rad/s).
std::string columnUnit(const std::string& run_dir, const std::string& column);

}  // namespace vmsim::render
