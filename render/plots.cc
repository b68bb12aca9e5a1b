#include "render/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <sys/stat.h>

#include "core/io/atomic_file.h"
#include "render/subprocess.h"
#include "sim/log/run_log.h"

namespace vmsim::render {
namespace {

// Tableau 10 with black in place of its grey (grey is kept for reference curves).
constexpr const char* kColors[10] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                     "#8c564b", "#e377c2", "#000000", "#bcbd22", "#17becf"};
constexpr int kDashes[4] = {1, 2, 4, 3};  // solid, dashed, dash-dot, dotted

// One output terminal and the text metrics the layout needs (as fractions of the figure).
struct Terminal {
  std::string setup;    // "set terminal ...; set output ..."
  double char_w = 0.0;  // width of one legend character / figure width
  double line_h = 0.0;  // height of one text line / figure height
};

// gnuplot single-quoted string: a quote is written twice.
std::string gnuplotQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", v);
  return text;
}

std::string fraction(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", v);
  return text;
}

std::size_t longestTitle(const Figure& f) {
  std::size_t n = 0;
  for (const PlotPanel& p : f.panels) {
    for (const PlotSeries& s : p.series) n = std::max(n, s.title.size());
  }
  return n;
}

// Palette entry of every series: explicit ones as given, the others in order of appearance.
std::vector<std::vector<int>> paletteIndices(const Figure& f) {
  std::vector<std::vector<int>> idx;
  int next = 0;
  for (const PlotPanel& p : f.panels) {
    for (const PlotSeries& s : p.series) next = std::max(next, s.palette_index + 1);
  }
  for (const PlotPanel& p : f.panels) {
    idx.emplace_back();
    for (const PlotSeries& s : p.series) {
      const bool own = s.palette_index < 0 && s.color.empty() && !s.x.empty();
      idx.back().push_back(s.palette_index >= 0 ? s.palette_index : (own ? next++ : 0));
    }
  }
  return idx;
}

std::string dataBlocks(const Figure& f) {
  std::string s;
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const PlotPanel& panel = f.panels[p];
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const PlotSeries& series = panel.series[i];
      s += "$D" + std::to_string(p) + "_" + std::to_string(i) + " << EOD\n";
      for (std::size_t k = 0; k < series.x.size() && k < series.y.size(); ++k) {
        const double y = series.y[k];
        s += number(series.x[k]) + ' ' + number(panel.log_y && !(y > 0.0) ? NAN : y) + '\n';
      }
      s += "EOD\n";
    }
  }
  return s;
}

std::string plotCommand(const PlotPanel& panel, std::size_t p, const std::vector<int>& palette) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const PlotSeries& series = panel.series[i];
    if (i > 0) s += ", \\\n     ";
    if (series.x.empty()) {  // a legend entry only
      s += "keyentry with " + std::string(series.style == SeriesStyle::kPoints ? "points" : "lines");
      if (series.style == SeriesStyle::kPoints)
        s += " pt " + std::to_string(series.point_type) + " ps " + number(series.point_size);
      else
        s += " lw " + number(series.line_width) + " dt " + std::to_string(std::max(series.dash, 1));
      s += " lc rgb " + gnuplotQuoted(series.color.empty() ? "#000000" : series.color) + " title " +
           gnuplotQuoted(series.title);
      continue;
    }
    s += "$D" + std::to_string(p) + "_" + std::to_string(i) + " using 1:2";
    CurveStyle st = series.color.empty() ? paletteStyle(palette[i]) : CurveStyle{series.color, 1};
    if (series.dash > 0) st.dash = series.dash;
    if (series.style == SeriesStyle::kPoints) {
      s += " with points pt " + std::to_string(series.point_type) + " ps " + number(series.point_size);
      s += " lc rgb " + gnuplotQuoted(st.color);
    } else {
      s += " with lines lw " + number(series.line_width) + " dt " + std::to_string(st.dash);
      s += " lc rgb " + gnuplotQuoted(st.color);
    }
    s += series.title.empty() ? " notitle" : " title " + gnuplotQuoted(series.title);
  }
  return s + "\n";
}

// The figure for one terminal. Panels share the left and right edges (fixed screen
// margins) so their time axes line up; the legend sits in the right margin.
std::string figureBody(const Figure& f, const Terminal& term) {
  const std::vector<std::vector<int>> palette = paletteIndices(f);
  const double key_w = std::min(0.5, term.char_w * static_cast<double>(longestTitle(f) + 7));
  const double left = 12.0 * term.char_w;
  const double right = 1.0 - key_w - 1.0 * term.char_w;
  const double top = 1.0 - 2.2 * term.line_h;
  const double bottom = 3.2 * term.line_h;
  const double gap = 0.8 * term.line_h;
  const std::size_t n = f.panels.size();
  const double panel_h = (top - bottom - gap * static_cast<double>(n - 1)) / static_cast<double>(n);

  std::string s;
  s += "set multiplot title " + gnuplotQuoted(f.title) + "\n";
  s += "set grid\nset datafile missing 'NaN'\n";
  s += "set lmargin at screen " + fraction(left) + "\n";
  if (f.equal_axes) {
    s += "set size ratio -1\n";  // gnuplot fits the equal-scale box inside the margins
    s += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";  // marks off the border
  }
  s += "set rmargin at screen " + fraction(right) + "\n";
  for (std::size_t p = 0; p < n; ++p) {
    const PlotPanel& panel = f.panels[p];
    const double hi = top - static_cast<double>(p) * (panel_h + gap);
    s += "set tmargin at screen " + fraction(hi) + "\n";
    s += "set bmargin at screen " + fraction(hi - panel_h) + "\n";
    // The panel's legend: its top-left corner right of the panel, level with its top.
    s += "set key at screen " + fraction(right + 1.5 * term.char_w) + ", screen " + fraction(hi) +
         " left top vertical Left reverse noopaque nobox samplen 3\n";
    s += "set ylabel " + gnuplotQuoted(panel.ylabel) + "\n";
    const bool last = p + 1 == n;
    s += last ? "set format x '%g'\nset xlabel " + gnuplotQuoted(f.xlabel) + "\n" : "set format x ''\nunset xlabel\n";
    s += panel.log_y ? "set logscale y\nset format y '%g'\n" : "unset logscale y\nset format y '%g'\n";
    s += plotCommand(panel, p, palette[p]);
  }
  s += "unset multiplot\nunset output\n";
  return s;
}

bool anyCurve(const Figure& f) {
  for (const PlotPanel& p : f.panels) {
    if (!p.series.empty()) return true;
  }
  return false;
}

bool nonEmptyFile(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && st.st_size > 0;
}

std::string replaceExtension(const std::string& path, const std::string& ext) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

}  // namespace

PlotSeries curve(std::string title, std::vector<double> x, std::vector<double> y) {
  PlotSeries s;
  s.title = std::move(title);
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

CurveStyle paletteStyle(int i) {
  const int k = std::max(i, 0);
  return {kColors[k % 10], kDashes[(k / 10) % 4]};
}

std::string figureScript(const Figure& f, const std::string& png_path, const std::string& pdf_path,
                         const std::string& svg_path, const PlotOptions& o) {
  // Text metrics: sans 11 pt on a 1000 px wide PNG (pngcairo draws 1 pt = 1 px): a legend
  // character is ~8 px wide (with a margin for wide letters), a line of text ~18 px. The vector copy is laid out for a
  // page: the PNG's proportions at 6.5 in wide (a text width) with sans 9 pt.
  const double w = static_cast<double>(o.width), h = static_cast<double>(o.height);
  const std::string size = std::to_string(o.width) + "," + std::to_string(o.height);
  Terminal png{
      "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
      "  set terminal pngcairo size " +
          size +
          " noenhanced font 'sans,11' linewidth 1.2\n"
          "} else {\n  set terminal png size " +
          size +
          " noenhanced\n}\n"
          "set output " +
          gnuplotQuoted(png_path) + "\n",
      8.0 / w, 18.0 / h};
  const double page_w = 6.5 * 72.0, page_h = page_w * h / w;  // [pt]
  const std::string page = number(page_w / 72.0) + "in," + number(page_h / 72.0) + "in";
  Terminal vec{
      "if (strstrt(GPVAL_TERMINALS, 'pdfcairo') > 0) {\n"
      "  set terminal pdfcairo size " +
          page +
          " noenhanced font 'sans,9' linewidth 1.0\n"
          "  set output " +
          gnuplotQuoted(pdf_path) +
          "\n"
          "} else {\n"
          "  set terminal svg size " +
          number(page_w) + "," + number(page_h) +
          " noenhanced font 'sans,9' dynamic\n"
          "  set output " +
          gnuplotQuoted(svg_path) + "\n}\n",
      6.0 / page_w, 12.5 / page_h};
  std::string s = dataBlocks(f);
  s += png.setup + figureBody(f, png);
  if (o.vector_copy) s += "reset\n" + vec.setup + figureBody(f, vec);
  return s;
}

FigureFiles writeFigure(const Figure& f, const std::string& out_png, const PlotOptions& o) {
  if (!anyCurve(f)) throw std::runtime_error("plot '" + out_png + "': nothing to plot");
  if (o.width <= 0 || o.height <= 0) throw std::runtime_error("plot '" + out_png + "': bad size");
  const std::string pdf = replaceExtension(out_png, ".pdf");
  const std::string svg = replaceExtension(out_png, ".svg");
  const std::string tmp_png = temporaryPathFor(out_png, ".png");
  const std::string tmp_pdf = temporaryPathFor(pdf, ".pdf");
  const std::string tmp_svg = temporaryPathFor(svg, ".svg");
  auto remove_all = [&] {
    for (const std::string* p : {&tmp_png, &tmp_pdf, &tmp_svg}) discardFile(*p);
  };
  Subprocess gnuplot({"gnuplot"}, "draw plot '" + out_png + "'");
  const std::string script = figureScript(f, tmp_png, tmp_pdf, tmp_svg, o);
  const bool sent = gnuplot.writeAll(script.data(), script.size());
  const int status = gnuplot.wait();
  const bool vector_ok = !o.vector_copy || nonEmptyFile(tmp_pdf) || nonEmptyFile(tmp_svg);
  if (!sent || status != 0 || !nonEmptyFile(tmp_png) || !vector_ok) {
    remove_all();
    throw std::runtime_error("gnuplot failed drawing '" + out_png + "' (exit status " + std::to_string(status) +
                             "): " + gnuplot.stderrText());
  }
  FigureFiles files;
  publishFile(tmp_png, out_png);
  files.png = out_png;
  if (o.vector_copy) {
    const bool is_pdf = nonEmptyFile(tmp_pdf);
    files.vector = is_pdf ? pdf : svg;
    publishFile(is_pdf ? tmp_pdf : tmp_svg, files.vector);
  }
  remove_all();
  return files;
}

}  // namespace vmsim::render
