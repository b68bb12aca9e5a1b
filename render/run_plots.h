// The figures of a run and of a sweep, read from the runs' log.csv (columns by name) and,
// where present, summary.json (units of the columns, the task, the arm's workspace):
//   error_norm      position error |p_d - p| [m] (and, pose task, orientation error [rad] in
//                   its own panel) against time
//   velocities      the commanded zeta_i against time, one panel per unit (rad/s, m/s)
//   manipulability  sqrt(det J J^T) and sigma_min(J) against time, one panel each
//   path            see render/path_plot.h
//   tasks, joints, vehicle, effort   where the run has them, see render/study_plots.h
// Each as NAME.png plus its vector copy NAME.pdf (or .svg), see render/plots.h.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/plots.h"
#include "sim/log/run_log.h"

namespace vmsim::render {

// The file stems writeRunPlots may write, in order: the first four always, the others where
// the run has what they show.
const std::vector<std::string>& runPlotNames();

// The figures of runPlotNames() that apply, in that order, built from <run_dir>/log.csv,
// summary.json and (ranges, limits) config.effective.yaml.
std::vector<std::pair<std::string, Figure>> runFigures(const std::string& run_dir, const PlotOptions& options = {});

// Reads <run_dir>/log.csv (t, pos_err, ori_err, zeta_*, manipulability, sigma_min,
// target_*, ee_*) and writes the run figures into run_dir. Throws std::runtime_error naming
// the file and the missing column. Returns the stems written, in order.
std::vector<std::string> writeRunPlots(const std::string& run_dir, const PlotOptions& options = {});

// pos_err vs t of several runs in one figure: runs = {(legend label, path of log.csv), ...}.
void writeErrorOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                           const PlotOptions& options = {});

// The tasks overlay of a stack sweep: each stack level's error norm (err_<task>) of several
// runs = {(legend label, run directory), ...} against time, one panel per task (in first-seen
// order over the runs; its unit from taskErrorUnit and the first run's summary.json), on a log
// axis where a panel has a positive value, one colour per run (the runs' legend in the first
// panel). A run without a task has no curve in its panel. Throws std::runtime_error for no run
// or no err_ column.
void writeTasksOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                           const PlotOptions& options = {});

// The unit of a log column: from <run_dir>/summary.json's "columns" when it lists the name,
// else from the naming scheme (zeta_ of a vehicle's linear DOFs: m/s; other zeta_: rad/s).
std::string columnUnit(const std::string& run_dir, const std::string& column);
// columnUnit of every column of `log`, summary.json read once.
std::map<std::string, std::string> columnUnits(const std::string& run_dir, const CsvLog& log);

}  // namespace vmsim::render
