// Figures drawn by gnuplot (a subprocess): one or more panels stacked over a shared x axis,
// each with its own y axis (one unit per panel), the legend outside the data area (right of
// the panels), and a palette of 10 colours x 4 dash patterns (40 distinct curve styles).
// Each figure is written twice: NAME.png (pngcairo, else png) and a vector copy for papers,
// NAME.pdf (pdfcairo) or, where gnuplot has no cairo, NAME.svg. Same font family and sizes in
// every figure (sans 11 pt at the default 1000 x 600 px).
// Text never leaves the canvas: the legend is as wide as its longest entry (measured with the
// font's advance widths), entries too long for 40% of the width are wrapped onto several
// lines, and a figure whose legends need more height than the canvas gives is drawn taller.
// The y axes of linear panels get ticks of a 1-2-5 step and as many digits as the step needs,
// so no two tick labels of an axis read the same (a near-constant series included).
#pragma once

#include <string>
#include <vector>

namespace vmsim::render {

struct PlotOptions {
  int width = 1000;         // [px] of the PNG; the vector copy has the same proportions
  int height = 600;         // [px]
  bool log_y = false;       // logarithmic y axis on the error panels (non-positive values dropped)
  bool vector_copy = true;  // also write the PDF / SVG copy
  bool svg_copy = false;    // the vector copy as SVG even where gnuplot has cairo (web pages)
};

enum class SeriesStyle {
  kLine,    // a line through the points
  kPoints,  // markers only (start / end marks, a static target)
  kBand,    // the area between y and y2, filled translucent (a range, a margin zone)
};

// One curve.
struct PlotSeries {
  std::string title;      // legend entry; "" = not in the legend
  std::vector<double> x;  // same length as y
  std::vector<double> y;
  std::vector<double> y2;  // kBand: the other edge, same length as y
  SeriesStyle style = SeriesStyle::kLine;
  int palette_index = -1;  // colour + dash pattern: -1 = the next unused one; >= 0 reuses that entry
  std::string color;       // "#rrggbb" overrides the palette colour (e.g. grey for reference curves)
  int dash = 0;            // gnuplot dash type when `color` is given (1 solid, 2 dashed, 3 dotted)
  int point_type = 7;      // gnuplot point type for kPoints (7 filled circle, 5 filled square, 2 cross)
  double point_size = 1.5;
  double line_width = 2.0;
  double fill_opacity = 0.2;  // kBand: 0 (clear) .. 1 (solid)
};

// A line series with the default style.
PlotSeries curve(std::string title, std::vector<double> x, std::vector<double> y);

// One panel: a y axis with one unit.
struct PlotPanel {
  std::string ylabel;  // with the unit, e.g. "position error [m]"
  bool log_y = false;
  std::vector<PlotSeries> series;
  double y_pad = 0;  // linear axis: room above and below the data, a fraction of its span (lines off the frame)
};

struct Figure {
  std::string title;
  std::string xlabel;             // with units, e.g. "time [s]"
  std::vector<PlotPanel> panels;  // stacked top to bottom, sharing the x range
  bool equal_axes = false;        // one metre on x = one metre on y (path figures; one panel)
  int min_panel_px = 0;           // each panel at least this tall in the PNG (many panels): the canvas grows
};

// The style of palette entry i (i >= 0): a colour "#rrggbb" and a gnuplot dash type. The
// pairs are distinct for i = 0 .. 39.
struct CurveStyle {
  std::string color;
  int dash = 1;
};
CurveStyle paletteStyle(int i);

// Ticks of a linear y axis over [lo, hi]: a 1-2-5 step giving at most `max_ticks` + 1 ticks,
// the axis from `first` to `last` (multiples of the step that enclose the data; a constant
// series gets +-1% of its value, or +-1 at 0), and a printf format with the digits the step
// needs ("%.3f", or "%.2e" for very small or large values).
struct AxisTicks {
  double first = 0, step = 1, last = 1;
  std::string format = "%g";
};
AxisTicks linearTicks(double lo, double hi, int max_ticks);

// A legend entry broken into lines of at most `max_em` em (the font's size) at ", " or
// spaces (a longer word is cut). `textWidthEm` is the width of one line of sans text in em
// (DejaVu Sans advance widths; a byte of a multi-byte character counts 1 em).
std::vector<std::string> wrapLegendTitle(const std::string& title, double max_em);
double textWidthEm(const std::string& text);

// The files a figure was written to.
struct FigureFiles {
  std::string png;
  std::string vector;  // "" when PlotOptions::vector_copy is false
};

// The PNG height [px] writeFigure uses: options.height, or more when the legends need it.
int figureHeight(const Figure& figure, const PlotOptions& options);

// Writes `figure` to `out_png` and its vector copy beside it (same stem, .pdf or .svg);
// temp files + rename. Throws std::runtime_error naming the path if gnuplot is missing or
// fails, or the figure has no curve.
FigureFiles writeFigure(const Figure& figure, const std::string& out_png, const PlotOptions& options = {});

// The gnuplot script writeFigure sends (for the given output paths), for tests and debugging.
std::string figureScript(const Figure& figure, const std::string& png_path, const std::string& pdf_path,
                         const std::string& svg_path, const PlotOptions& options);

}  // namespace vmsim::render
