#include "render/study_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <mujoco/mujoco.h>

#include "core/config/config.h"
#include "sim/controller_setup.h"
#include "sim/plant.h"
#include "sim/vehicles/floating_base.h"

namespace vmsim::render {
namespace {

constexpr const char* kRangeGrey = "#7f7f7f";
constexpr const char* kMarginRed = "#d62728";

std::string unitOf(const std::map<std::string, std::string>& units, const std::string& column) {
  const auto it = units.find(column);
  return it == units.end() ? "" : it->second;
}

std::string withUnit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " [" + unit + "]";
}

// The panel of `figure` labelled `ylabel`, appended when new.
PlotPanel& panelFor(Figure* figure, const std::string& ylabel, bool log_y) {
  for (PlotPanel& p : figure->panels) {
    if (p.ylabel == ylabel) return p;
  }
  figure->panels.push_back({ylabel, log_y, {}});
  return figure->panels.back();
}

bool varies(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi - lo > 1e-9;
}

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

std::vector<double> constant(std::size_t n, double v) { return std::vector<double>(n, v); }

// The next palette entry of panel p: one per series drawn in palette colours.
int nextPalette(const PlotPanel& p) {
  return static_cast<int>(
      std::count_if(p.series.begin(), p.series.end(), [](const PlotSeries& s) { return s.color.empty(); }));
}

void addCurve(PlotPanel* p, std::string title, const std::vector<double>& t, const std::vector<double>& y) {
  const int palette = nextPalette(*p);
  p->series.push_back(curve(std::move(title), t, y));
  p->series.back().palette_index = palette;
}

// A filled band between lo and hi over the run's time span.
PlotSeries band(std::string title, const std::vector<double>& t, double lo, double hi, const char* color,
                double opacity) {
  PlotSeries s = curve(std::move(title), {t.front(), t.back()}, {lo, lo});
  s.y2 = {hi, hi};
  s.style = SeriesStyle::kBand;
  s.color = color;
  s.fill_opacity = opacity;
  return s;
}

// The set-based tasks' activation columns: activation_<task> (in [0, 1]) or active_<task>.
std::vector<std::string> activationColumns(const CsvLog& log) {
  std::vector<std::string> names = log.namesWithPrefix("activation_");
  for (const std::string& n : log.namesWithPrefix("active_")) names.push_back(n);
  return names;
}

Figure tasksFigure(const CsvLog& log, const std::string& ee_space) {
  Figure f;
  f.title = "Task stack: error of each level (highest priority first), activations";
  f.xlabel = "time [s]";
  const std::vector<double>& t = log.column("t");
  int level = 0;
  for (const std::string& col : log.namesWithPrefix("err_")) {
    const std::string task = col.substr(4);
    const std::string unit = taskErrorUnit(task, ee_space);
    PlotPanel& p = panelFor(&f, withUnit("error norm", unit.empty() ? "mixed" : unit), true);
    p.series.push_back(curve("level " + std::to_string(++level) + ": " + task, t, log.column(col)));
  }
  for (PlotPanel& p : f.panels) {  // a log axis needs a positive value (a level always at 0: linear)
    bool positive = false;
    for (const PlotSeries& s : p.series)
      positive = positive || std::any_of(s.y.begin(), s.y.end(), [](double v) { return v > 0 && std::isfinite(v); });
    p.log_y = positive;
  }
  for (const std::string& col : activationColumns(log)) {
    const bool fraction = col.rfind("activation_", 0) == 0;
    PlotPanel& p = panelFor(&f, fraction ? "activation [0, 1]" : "active rows", false);
    p.series.push_back(curve(col.substr(col.find('_') + 1), t, log.column(col)));
  }
  return f;
}

void addJointPanel(Figure* f, const CsvLog& log, const RunModelInfo::Joint& j, const std::string& unit, int palette) {
  const std::vector<double>& t = log.column("t");
  PlotPanel p{withUnit(j.name, unit), false, {}};
  if (j.lo <= j.hi) {
    p.series.push_back(band(palette == 0 ? "range" : "", t, j.lo, j.hi, kRangeGrey, 0.12));
    const double m = std::min(j.margin, 0.5 * (j.hi - j.lo));
    if (m > 0) {
      p.series.push_back(band(palette == 0 ? "margin zone" : "", t, j.lo, j.lo + m, kMarginRed, 0.35));
      p.series.push_back(band("", t, j.hi - m, j.hi, kMarginRed, 0.35));
    }
  }
  p.series.push_back(curve("q_" + j.name, t, log.column("q_" + j.name)));
  p.series.back().palette_index = palette;
  f->panels.push_back(std::move(p));
}

Figure jointsFigure(const CsvLog& log, const RunModelInfo& model, const std::map<std::string, std::string>& units) {
  Figure f;
  f.title = "Controlled joints against their ranges";
  f.xlabel = "time [s]";
  f.min_panel_px = 110;
  std::vector<RunModelInfo::Joint> joints;
  for (const std::string& col : log.namesWithPrefix("q_")) {
    RunModelInfo::Joint j;
    j.name = col.substr(2);
    for (const RunModelInfo::Joint& known : model.joints) {
      if (known.name == j.name) j = known;
    }
    joints.push_back(j);
  }
  for (std::size_t k = 0; k < joints.size(); ++k)
    addJointPanel(&f, log, joints[k], unitOf(units, "q_" + joints[k].name), static_cast<int>(k));
  return f;
}

// Measured nu_<k> (solid) against the commanded zeta_<k> (dashed, same colour), per unit.
void addVelocityPanels(Figure* f, const CsvLog& log, const std::map<std::string, std::string>& units) {
  const std::vector<double>& t = log.column("t");
  for (const std::string& col : log.namesWithPrefix("nu_")) {
    const std::string dof = col.substr(3);
    PlotPanel& p = panelFor(f, withUnit("nu", unitOf(units, col)), false);
    const int palette = nextPalette(p);
    addCurve(&p, dof + " measured", t, log.column(col));
    if (log.has("zeta_" + dof)) {
      p.series.push_back(curve(dof + " commanded", t, log.column("zeta_" + dof)));
      p.series.back().color = paletteStyle(palette).color;
      p.series.back().dash = 2;
    }
  }
}

Figure vehicleFigure(const CsvLog& log, const std::map<std::string, std::string>& units) {
  Figure f;
  f.title = "Vehicle: pose, attitude and body velocity nu";
  f.xlabel = "time [s]";
  const std::vector<double>& t = log.column("t");
  PlotPanel& pos = panelFor(&f, "position [m]", false);
  for (const char* a : {"x", "y", "z"}) addCurve(&pos, a, t, log.column(std::string("vehicle_") + a));
  PlotPanel& att = panelFor(&f, "attitude [rad]", false);
  for (const char* a : {"roll", "pitch", "yaw"}) addCurve(&att, a, t, log.column(std::string("vehicle_") + a));
  if (log.has("altitude"))
    panelFor(&f, "altitude [m]", false).series.push_back(curve("altitude", t, log.column("altitude")));
  addVelocityPanels(&f, log, units);
  return f;
}

// +upper and -lower as thin dashed lines: grey "limit" where every curve of the panel has the
// same ones, else in the colour of its curve (palette entry `palette`).
void addLimitLines(PlotPanel* p, const std::vector<double>& t, std::pair<double, double> limit,
                   const std::string& title, int palette) {
  for (const double sign : {1.0, -1.0}) {
    const double at = sign > 0 ? limit.first : -limit.second;
    p->series.push_back(curve(sign > 0 ? title : "", {t.front(), t.back()}, constant(2, at)));
    p->series.back().color = palette < 0 ? kRangeGrey : paletteStyle(palette).color;
    p->series.back().dash = 2;
    p->series.back().line_width = 1.2;
  }
  p->y_pad = 0.06;  // the lines off the frame
}

// "+-80", or "+50 / -40" for a range that is not symmetric.
std::string limitText(std::pair<double, double> limit) {
  if (limit.first == limit.second) return "+-" + shortNumber(limit.first);
  return "+" + shortNumber(limit.first) + " / -" + shortNumber(limit.second);
}

// Columns `prefix`* into panels "label [unit]", each with its limit where the model has one.
void addEffortPanels(Figure* f, const CsvLog& log, const RunModelInfo& model,
                     const std::map<std::string, std::string>& units, const std::string& prefix,
                     const std::string& label) {
  const std::vector<double>& t = log.column("t");
  using Limit = std::pair<double, double>;                           // +upper, -lower magnitudes
  std::map<std::string, std::vector<std::pair<int, Limit>>> limits;  // panel -> (palette, limit)
  for (const std::string& col : log.namesWithPrefix(prefix)) {
    const std::string ylabel = withUnit(label, unitOf(units, col));
    PlotPanel& p = panelFor(f, ylabel, false);
    const int palette = nextPalette(p);
    addCurve(&p, col.substr(prefix.size()), t, log.column(col));
    const auto lim = model.effort_limit.find(col);
    const auto lower = model.effort_lower.find(col);
    const double up = lim == model.effort_limit.end() ? NAN : lim->second;
    limits[ylabel].emplace_back(palette, Limit{up, lower == model.effort_lower.end() ? up : lower->second});
  }
  for (const auto& [ylabel, list] : limits) {
    PlotPanel& p = panelFor(f, ylabel, false);
    const bool same = std::all_of(list.begin(), list.end(), [&](const auto& e) { return e.second == list[0].second; });
    if (same && std::isfinite(list[0].second.first)) {
      addLimitLines(&p, t, list[0].second, "limit " + limitText(list[0].second), -1);
      continue;
    }
    for (const auto& [palette, limit] : list) {
      if (std::isfinite(limit.first))
        addLimitLines(&p, t, limit, p.series[static_cast<std::size_t>(palette)].title + " limit", palette);
    }
  }
}

Figure effortFigure(const CsvLog& log, const RunModelInfo& model, const std::map<std::string, std::string>& units) {
  Figure f;
  f.title = "Effort: joint torques, thrusts and their wrench, wheel commands";
  f.xlabel = "time [s]";
  addEffortPanels(&f, log, model, units, "tau_", "joint effort");
  addEffortPanels(&f, log, model, units, "thrust_", "thrust");
  addEffortPanels(&f, log, model, units, "wrench_", "thrust wrench");
  addEffortPanels(&f, log, model, units, "wheel_cmd_", "wheel command");
  return f;
}

bool movingVehicle(const CsvLog& log) {
  for (const char* a : {"x", "y", "z", "roll", "pitch", "yaw"}) {
    const std::string col = std::string("vehicle_") + a;
    if (!log.has(col)) return false;
    if (varies(log.column(col))) return true;
  }
  return false;
}

// The magnitude of the effort limit of joint j's actuators (force range, or a motor's
// control range times its gear) and of the torque loop's; +inf when none.
double jointEffortLimit(const mjModel* m, int j, double torque_limit) {
  double lim = torque_limit < 1e9 ? torque_limit : INFINITY;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) continue;
    const double gear = std::abs(m->actuator_gear[6 * a]);
    if (m->actuator_forcelimited[a]) {
      lim =
          std::min(lim, std::max(std::abs(m->actuator_forcerange[2 * a]), std::abs(m->actuator_forcerange[2 * a + 1])));
    } else if (m->actuator_ctrllimited[a] && m->actuator_biastype[a] == mjBIAS_NONE) {
      lim = std::min(
          lim, gear * std::max(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1])));
    }
  }
  return lim;
}

void addWheelLimits(const mjModel* m, const Plant& plant, RunModelInfo* info) {
  for (int a : plant.vehicleActuators()) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || !m->actuator_ctrllimited[a]) continue;
    const char* name = mj_id2name(m, mjOBJ_JOINT, m->actuator_trnid[2 * a]);
    if (name == nullptr) continue;
    info->effort_limit[std::string("wheel_cmd_") + name] =
        std::max(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1]));
  }
}

// A floating base's thrusters: thrust_<name> = gain x ctrl within gain x ctrlrange (forward
// and reverse differ: 50 N and 40 N on mjcf/rov8_arm4.xml; an unlimited ctrl has no limit).
void addThrustLimits(const Plant& plant, RunModelInfo* info) {
  const auto* floating = dynamic_cast<const FloatingBase*>(plant.vehicle());
  if (floating == nullptr) return;
  const ThrusterLayout& t = floating->thrusters();
  for (int j = 0; j < t.size(); ++j) {
    const double a = t.gain[j] * t.hi[j], b = t.gain[j] * t.lo[j];  // the thrust at the ctrl bounds
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    const std::string col = "thrust_" + t.names[static_cast<std::size_t>(j)];
    info->effort_limit[col] = std::max(0.0, std::max(a, b));
    info->effort_lower[col] = std::max(0.0, -std::min(a, b));
  }
}

}  // namespace

RunModelInfo runModelInfo(const std::string& run_dir) {
  RunModelInfo info;
  try {
    const Config config = loadConfigFile(runFile(run_dir, "config.effective.yaml"));
    const Plant plant(config);
    const mjModel* m = plant.model();
    const JointRanges ranges = plant.armRanges();
    double margin = 0;
    for (const TaskParams& t : controllerSettings(config, plant).tasks) {
      if (t.type == TaskType::JointLimits) margin = t.margin;
    }
    for (int k = 0; k < plant.armDof(); ++k) {
      RunModelInfo::Joint j;
      j.name = plant.armJointNames()[static_cast<std::size_t>(k)];
      if (ranges.limited(k)) {
        j.lo = ranges.lo[k];
        j.hi = ranges.hi[k];
        j.margin = margin;
      }
      info.joints.push_back(j);
      const double lim =
          jointEffortLimit(m, plant.armJointIds()[static_cast<std::size_t>(k)], config.low_level.torque_limit);
      if (std::isfinite(lim)) info.effort_limit["tau_" + j.name] = lim;
    }
    addWheelLimits(m, plant, &info);
    addThrustLimits(plant, &info);
  } catch (const std::exception&) {
    return {};  // no config, or a model that moved: the figures draw without bands
  }
  return info;
}

std::string taskErrorUnit(const std::string& task, const std::string& ee_space) {
  std::string type = task;  // without a repeat suffix _2, _3, ...
  const std::size_t us = type.find_last_of('_');
  if (us != std::string::npos && us + 1 < type.size() &&
      std::all_of(type.begin() + static_cast<long>(us) + 1, type.end(), [](char c) { return c >= '0' && c <= '9'; }))
    type = type.substr(0, us);
  if (type == "ee") return ee_space == "position" || ee_space.empty() ? "m" : "";
  if (type == "joint_limits" || type == "posture" || type == "vehicle_attitude" || type == "vehicle_heading")
    return "rad";
  if (type == "vehicle_altitude" || type == "obstacle") return "m";  // the depth into the margin
  return "";
}

std::vector<std::pair<std::string, Figure>> studyFigures(const CsvLog& log, const RunModelInfo& model,
                                                         const std::string& ee_space,
                                                         const std::map<std::string, std::string>& units) {
  std::vector<std::pair<std::string, Figure>> out;
  if (!log.has("t") || log.rows() == 0) return out;
  if (log.namesWithPrefix("err_").size() > 1) out.emplace_back("tasks", tasksFigure(log, ee_space));
  if (!log.namesWithPrefix("q_").empty()) out.emplace_back("joints", jointsFigure(log, model, units));
  if (movingVehicle(log)) out.emplace_back("vehicle", vehicleFigure(log, units));
  const Figure effort = effortFigure(log, model, units);
  if (!effort.panels.empty()) out.emplace_back("effort", effort);
  return out;
}

}  // namespace vmsim::render
