#include "render/plots.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <sys/stat.h>

#include "core/atomic_file.h"
#include "render/subprocess.h"
#include "sim/run_log.h"

namespace vmsim::render {
namespace {

// gnuplot single-quoted string: a quote is written twice.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out + "'";
}

void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "NaN";
    return;
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", v);
  out += text;
}

bool anyPositive(const std::vector<double>& v) {
  for (double x : v) {
    if (x > 0.0 && std::isfinite(x)) return true;
  }
  return false;
}

bool anyNonZero(const std::vector<double>& v) {
  for (double x : v) {
    if (x != 0.0 && std::isfinite(x)) return true;
  }
  return false;
}

std::string gnuplotScript(const LinePlot& plot, const std::string& out_path,
                          const PlotOptions& o) {
  std::string s;
  const std::string size = std::to_string(o.width) + "," + std::to_string(o.height);
  s += "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
       "  set terminal pngcairo size " + size + " noenhanced font 'sans,11' linewidth 1.5\n"
       "} else {\n"
       "  set terminal png size " + size + " noenhanced\n"
       "}\n";
  s += "set output " + quoted(out_path) + "\n";
  s += "set title " + quoted(plot.title) + "\n";
  s += "set xlabel " + quoted(plot.xlabel) + "\n";
  s += "set ylabel " + quoted(plot.ylabel) + "\n";
  s += "set grid\nset key top right box opaque\nset datafile missing 'NaN'\n";
  bool uses_y2 = false;
  for (const auto& series : plot.series) uses_y2 = uses_y2 || series.second_axis;
  if (uses_y2) {
    s += "set ytics nomirror\nset y2tics\nset y2label " + quoted(plot.y2label) + "\n";
  }
  if (plot.log_y) {
    s += "set logscale y\nset format y '%g'\n";
    if (uses_y2) s += "set logscale y2\nset format y2 '%g'\n";
  }
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const PlotSeries& series = plot.series[i];
    s += "$D" + std::to_string(i) + " << EOD\n";
    for (std::size_t k = 0; k < series.x.size() && k < series.y.size(); ++k) {
      appendNumber(s, series.x[k]);
      s += ' ';
      const double y = series.y[k];
      appendNumber(s, plot.log_y && !(y > 0.0) ? NAN : y);
      s += '\n';
    }
    s += "EOD\n";
  }
  s += "plot ";
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    if (i > 0) s += ", \\\n     ";
    s += "$D" + std::to_string(i) + " using 1:2 with lines lw 1.5";
    if (plot.series[i].second_axis) s += " axes x1y2";
    s += " title " + quoted(plot.series[i].title);
  }
  s += "\nunset output\n";
  return s;
}

std::string joinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

}  // namespace

void writeLinePlot(const LinePlot& plot, const std::string& out_png, const PlotOptions& o) {
  if (plot.series.empty()) {
    throw std::runtime_error("plot '" + out_png + "': nothing to plot");
  }
  if (o.width <= 0 || o.height <= 0) {
    throw std::runtime_error("plot '" + out_png + "': bad size");
  }
  const std::string tmp = temporaryPathFor(out_png, ".png");
  Subprocess gnuplot({"gnuplot"}, "draw plot '" + out_png + "'");
  const std::string script = gnuplotScript(plot, tmp, o);
  const bool sent = gnuplot.writeAll(script.data(), script.size());
  const int status = gnuplot.wait();
  struct stat st {};
  if (!sent || status != 0 || stat(tmp.c_str(), &st) != 0 || st.st_size == 0) {
    discardFile(tmp);
    throw std::runtime_error("gnuplot failed drawing '" + out_png + "' (exit status " +
                             std::to_string(status) + "): " + gnuplot.stderrText());
  }
  publishFile(tmp, out_png);
}

void writeRunPlots(const std::string& run_dir, const PlotOptions& o) {
  const CsvLog log = readCsvLog(joinPath(run_dir, "log.csv"));
  const std::vector<double>& t = log.column(log_column::kTime);

  LinePlot error;
  error.title = "Task error";
  error.xlabel = "time [s]";
  error.ylabel = "position error norm [m]";
  error.y2label = "orientation error [rad]";
  const std::vector<double>& pos_err = log.column(log_column::kPositionError);
  error.log_y = o.log_error && anyPositive(pos_err);
  error.series.push_back({"position error |p_d - p| [m]", t, pos_err, false});
  if (log.has(log_column::kOrientationError) && anyNonZero(log.column(log_column::kOrientationError))) {
    error.series.push_back({"orientation error [rad]", t, log.column(log_column::kOrientationError), true});
  }
  writeLinePlot(error, joinPath(run_dir, "error_norm.png"), o);

  LinePlot velocities;
  velocities.title = "Commanded quasi-velocities zeta";
  velocities.xlabel = "time [s]";
  velocities.ylabel = "velocity [rad/s (joints, vehicle rates) or m/s (vehicle linear)]";
  const std::vector<std::string> zetas = log.namesWithPrefix(log_column::kZetaPrefix);
  if (zetas.empty()) {
    throw std::runtime_error("'" + log.path + "': no 'zeta_*' columns to plot velocities");
  }
  for (const auto& name : zetas) velocities.series.push_back({name, t, log.column(name), false});
  writeLinePlot(velocities, joinPath(run_dir, "velocities.png"), o);

  LinePlot manip;
  manip.title = "Manipulability";
  manip.xlabel = "time [s]";
  manip.ylabel = "sqrt(det(J J^T)), sigma_min(J) [Jacobian units]";
  manip.series.push_back({"manipulability sqrt(det(J J^T))", t, log.column(log_column::kManipulability),
                          false});
  manip.series.push_back({"sigma_min(J)", t, log.column(log_column::kSigmaMin), false});
  writeLinePlot(manip, joinPath(run_dir, "manipulability.png"), o);
}

void writeErrorOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs,
                           const std::string& out_png, const PlotOptions& o) {
  if (runs.empty()) throw std::runtime_error("overlay plot '" + out_png + "': no runs given");
  LinePlot plot;
  plot.title = "Position error, " + std::to_string(runs.size()) + " runs";
  plot.xlabel = "time [s]";
  plot.ylabel = "position error norm [m]";
  bool positive = false;
  for (const auto& [label, path] : runs) {
    const CsvLog log = readCsvLog(path);
    plot.series.push_back({label, log.column(log_column::kTime), log.column(log_column::kPositionError), false});
    positive = positive || anyPositive(plot.series.back().y);
  }
  plot.log_y = o.log_error && positive;
  writeLinePlot(plot, out_png, o);
}

}  // namespace vmsim::render
