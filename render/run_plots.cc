#include "render/run_plots.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/io/text_file.h"
#include "render/path_plot.h"
#include "render/study_plots.h"
#include "sim/log/run_log.h"

namespace vmsim::render {
namespace {

bool anyNonZero(const std::vector<double>& v) {
  for (double x : v) {
    if (x != 0.0 && std::isfinite(x)) return true;
  }
  return false;
}

bool anyPositive(const std::vector<double>& v) {
  for (double x : v) {
    if (x > 0.0 && std::isfinite(x)) return true;
  }
  return false;
}

PlotPanel errorPanel(const std::string& ylabel, bool log_y) {
  PlotPanel p;
  p.ylabel = ylabel;
  p.log_y = log_y;
  return p;
}

// The unit of a column by the naming scheme: the vehicle DOFs of zeta (floating u v w p q r,
// wheeled v omega), other zeta_ rad/s.
std::string schemeUnit(const std::string& column) {
  static const std::map<std::string, std::string> vehicle = {
      {"zeta_u", "m/s"},    {"zeta_v", "m/s"},     {"zeta_w", "m/s"},        {"zeta_p", "rad/s"},
      {"zeta_q", "rad/s"},  {"zeta_r", "rad/s"},   {"zeta_omega", "rad/s"},  {"zeta_surge", "m/s"},
      {"zeta_sway", "m/s"}, {"zeta_heave", "m/s"}, {"zeta_v_forward", "m/s"}};
  const auto it = vehicle.find(column);
  if (it != vehicle.end()) return it->second;
  return column.rfind("zeta_", 0) == 0 ? "rad/s" : "";
}

// summary.json's "task" (the ee task's space), "" where unknown.
std::string summaryTask(const std::string& run_dir) {
  std::string text;
  if (!readTextFile(runFile(run_dir, "summary.json"), &text)) return "";
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("task") && j["task"].is_string() ? j["task"].get<std::string>() : "";
}

}  // namespace

std::map<std::string, std::string> columnUnits(const std::string& run_dir, const CsvLog& log) {
  std::map<std::string, std::string> units;
  std::string text;
  if (readTextFile(runFile(run_dir, "summary.json"), &text)) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("columns") && j["columns"].is_array()) {
      for (const auto& c : j["columns"]) {
        if (c.is_object() && c.contains("name") && c["name"].is_string() && c.contains("unit") && c["unit"].is_string())
          units[c["name"].get<std::string>()] = c["unit"].get<std::string>();
      }
    }
  }
  for (const std::string& n : log.names) {
    if (units.count(n) == 0) units[n] = schemeUnit(n);
  }
  return units;
}

const std::vector<std::string>& runPlotNames() {
  static const std::vector<std::string> names = {"error_norm", "velocities", "manipulability", "path",
                                                 "tasks",      "joints",     "vehicle",        "effort"};
  return names;
}

std::string columnUnit(const std::string& run_dir, const std::string& column) {
  std::string text;  // a regular file of at most 64 MiB, else no units from it (a FIFO would hang)
  if (readTextFile(runFile(run_dir, "summary.json"), &text)) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("columns") && j["columns"].is_array()) {
      for (const auto& c : j["columns"]) {
        if (!c.is_object() || !c.contains("name") || c["name"] != column) continue;
        if (c.contains("unit") && c["unit"].is_string()) return c["unit"].get<std::string>();
      }
    }
  }
  return schemeUnit(column);
}

std::vector<std::pair<std::string, Figure>> runFigures(const std::string& run_dir, const PlotOptions& o) {
  const CsvLog log = readCsvLog(runFile(run_dir, "log.csv"));
  const std::vector<double>& t = log.column("t");

  Figure error;
  error.title = "Task error";
  error.xlabel = "time [s]";
  const std::vector<double>& pos_err = log.column("pos_err");
  error.panels.push_back(errorPanel("position error [m]", o.log_y && anyPositive(pos_err)));
  error.panels.back().series.push_back(curve("|p_d - p|", t, pos_err));
  error.panels.back().series.back().palette_index = 0;
  if (log.has("ori_err") && anyNonZero(log.column("ori_err"))) {
    const std::vector<double>& ori = log.column("ori_err");
    error.panels.push_back(errorPanel("orientation error [rad]", o.log_y && anyPositive(ori)));
    error.panels.back().series.push_back(curve("|rotvec(R_d R^T)|", t, ori));
    error.panels.back().series.back().palette_index = 1;
  }

  Figure velocities;
  velocities.title = "Commanded quasi-velocities zeta";
  velocities.xlabel = "time [s]";
  const std::vector<std::string> zetas = log.namesWithPrefix("zeta_");
  if (zetas.empty()) {
    throw std::runtime_error("'" + log.path + "': no 'zeta_*' columns to plot velocities");
  }
  std::vector<std::string> units;  // one panel per unit, in order of first appearance
  for (const auto& name : zetas) {
    const std::string unit = columnUnit(run_dir, name);
    std::size_t p = 0;
    while (p < units.size() && units[p] != unit) ++p;
    if (p == units.size()) {
      units.push_back(unit);
      velocities.panels.push_back({"velocity [" + unit + "]", false, {}});
    }
    velocities.panels[p].series.push_back(curve(name, t, log.column(name)));
  }

  Figure manip;
  manip.title = "Manipulability of the task Jacobian J";
  manip.xlabel = "time [s]";
  manip.panels.push_back({"sqrt(det(J J^T))", false, {curve("manipulability", t, log.column("manipulability"))}});
  manip.panels.back().series.back().palette_index = 0;
  manip.panels.push_back({"sigma_min(J)", false, {curve("smallest singular value", t, log.column("sigma_min"))}});
  manip.panels.back().series.back().palette_index = 1;
  std::vector<std::pair<std::string, Figure>> figures = {{"error_norm", error},
                                                         {"velocities", velocities},
                                                         {"manipulability", manip},
                                                         {"path", pathFigure({{"", run_dir}})}};
  for (auto& named : studyFigures(log, runModelInfo(run_dir), summaryTask(run_dir), columnUnits(run_dir, log)))
    figures.push_back(std::move(named));
  return figures;
}

std::vector<std::string> writeRunPlots(const std::string& run_dir, const PlotOptions& o) {
  std::vector<std::string> names;
  for (const auto& [name, figure] : runFigures(run_dir, o)) {
    writeFigure(figure, runFile(run_dir, name + ".png"), o);
    names.push_back(name);
  }
  return names;
}

void writeErrorOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                           const PlotOptions& o) {
  if (runs.empty()) throw std::runtime_error("overlay plot '" + out_png + "': no runs given");
  Figure fig;
  fig.title = "Position error, " + std::to_string(runs.size()) + " runs";
  fig.xlabel = "time [s]";
  fig.panels.push_back(errorPanel("position error [m]", false));
  bool positive = false;
  for (const auto& [label, path] : runs) {
    const CsvLog log = readCsvLog(path);
    fig.panels[0].series.push_back(curve(label, log.column("t"), log.column("pos_err")));
    positive = positive || anyPositive(fig.panels[0].series.back().y);
  }
  fig.panels[0].log_y = o.log_y && positive;
  writeFigure(fig, out_png, o);
}

namespace {

// One panel per task of the runs (first-seen order), each run's curve in its own palette entry.
Figure tasksOverlayFigure(const std::vector<std::pair<std::string, std::string>>& runs) {
  Figure fig;
  fig.title = "Task errors of the stack, " + std::to_string(runs.size()) + " runs (highest priority first)";
  fig.xlabel = "time [s]";
  const std::string ee_space = summaryTask(runs.front().second);
  std::map<std::string, std::size_t> panel_of;  // task -> panel
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const CsvLog log = readCsvLog(runFile(runs[r].second, "log.csv"));
    for (const std::string& col : log.namesWithPrefix("err_")) {
      const std::string task = col.substr(4);
      if (panel_of.count(task) == 0) {
        panel_of[task] = fig.panels.size();
        const std::string unit = taskErrorUnit(task, ee_space);
        fig.panels.push_back({task + " error [" + (unit.empty() ? "mixed" : unit) + "]", false, {}});
      }
      PlotSeries c = curve("", log.column("t"), log.column(col));
      c.palette_index = static_cast<int>(r);
      fig.panels[panel_of[task]].series.push_back(std::move(c));
    }
  }
  if (fig.panels.empty()) throw std::runtime_error("tasks overlay: the runs' logs have no err_<task> column");
  return fig;
}

}  // namespace

void writeTasksOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                           const PlotOptions& o) {
  if (runs.empty()) throw std::runtime_error("tasks overlay '" + out_png + "': no runs given");
  Figure fig = tasksOverlayFigure(runs);
  PlotPanel& first = fig.panels.front();
  for (std::size_t r = 0; r < runs.size(); ++r) {  // the runs' legend, in the first panel
    bool drawn = false;
    for (PlotSeries& c : first.series) {
      if (c.palette_index == static_cast<int>(r)) {
        c.title = runs[r].first;
        drawn = true;
      }
    }
    if (drawn) continue;
    PlotSeries entry = curve(runs[r].first, {}, {});  // a legend entry only: the run lacks this task
    const CurveStyle st = paletteStyle(static_cast<int>(r));
    entry.color = st.color;
    entry.dash = st.dash;
    entry.palette_index = static_cast<int>(r);
    first.series.push_back(std::move(entry));
  }
  std::stable_sort(first.series.begin(), first.series.end(),  // the legend in run order
                   [](const PlotSeries& a, const PlotSeries& b) { return a.palette_index < b.palette_index; });
  for (PlotPanel& p : fig.panels) {
    for (const PlotSeries& c : p.series) p.log_y = p.log_y || anyPositive(c.y);
  }
  writeFigure(fig, out_png, o);
}

}  // namespace vmsim::render
