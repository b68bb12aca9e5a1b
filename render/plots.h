// Run plots as PNG images, drawn by gnuplot (pngcairo terminal, else png) as a subprocess.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace vmsim::render {

struct PlotOptions {
  int width = 1000;        // [px] of the PNG
  int height = 600;        // [px]
  bool log_error = false;  // log-scale y axis for error plots (non-positive values dropped)
};

// One curve of a line plot.
struct PlotSeries {
  std::string title;       // legend entry
  std::vector<double> x;   // same length as y
  std::vector<double> y;
  bool second_axis = false;  // plot against the right-hand y axis (y2)
};

struct LinePlot {
  std::string title;
  std::string xlabel;      // with units, e.g. "time [s]"
  std::string ylabel;
  std::string y2label;     // used when a series has second_axis
  bool log_y = false;
  std::vector<PlotSeries> series;
};

// Writes `plot` to `out_png` (temp file + rename). Throws std::runtime_error naming the
// path if gnuplot is missing or fails.
void writeLinePlot(const LinePlot& plot, const std::string& out_png,
                   const PlotOptions& options = {});

// Reads <run_dir>/log.csv (columns by name: t, pos_err, ori_err, zeta_*, manipulability,
// sigma_min) and writes <run_dir>/error_norm.png, velocities.png, manipulability.png.
// Throws naming the file and the missing column.
void writeRunPlots(const std::string& run_dir, const PlotOptions& options = {});

// pos_err vs t of several runs in one plot: runs = {(legend label, path of log.csv), ...}.
void writeErrorOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs,
                           const std::string& out_png, const PlotOptions& options = {});

}  // namespace vmsim::render
