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

// One output terminal and its text metrics, in the terminal's own length unit (px for the
// PNG, pt for the vector copy): the canvas and the font's em and line height.
struct Terminal {
  std::string setup;  // "set terminal ...; set output ..."
  double width = 0.0, height = 0.0;
  double em = 0.0;    // the font size as drawn (pngcairo: 11 pt = 14.67 px at its 96 dpi)
  double line = 0.0;  // one line of text (legend entries, tick labels)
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

// A legend title of one or more lines: double-quoted, lines joined by gnuplot's "\n".
std::string gnuplotTitle(const std::vector<std::string>& lines) {
  std::string out = "\"";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += "\\n";
    for (char c : lines[i]) {
      if (c == '"' || c == '\\') out += '\\';
      out += c == '\n' ? ' ' : c;
    }
  }
  return out + "\"";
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
      const bool band = series.style == SeriesStyle::kBand;
      s += "$D" + std::to_string(p) + "_" + std::to_string(i) + " << EOD\n";
      for (std::size_t k = 0; k < series.x.size() && k < series.y.size(); ++k) {
        const double y = series.y[k];
        s += number(series.x[k]) + ' ' + number(panel.log_y && !(y > 0.0) ? NAN : y);
        if (band) {
          const double y2 = k < series.y2.size() ? series.y2[k] : NAN;
          s += ' ' + number(panel.log_y && !(y2 > 0.0) ? NAN : y2);
        }
        s += '\n';
      }
      s += "EOD\n";
    }
  }
  return s;
}

std::string seriesStyle(const PlotSeries& series, int palette) {
  CurveStyle st = series.color.empty() ? paletteStyle(palette) : CurveStyle{series.color, 1};
  if (series.dash > 0) st.dash = series.dash;
  switch (series.style) {
    case SeriesStyle::kPoints:
      return " with points pt " + std::to_string(series.point_type) + " ps " + number(series.point_size) + " lc rgb " +
             gnuplotQuoted(st.color);
    case SeriesStyle::kBand:
      return " with filledcurves fs transparent solid " + number(std::clamp(series.fill_opacity, 0.0, 1.0)) +
             " noborder lc rgb " + gnuplotQuoted(st.color);
    case SeriesStyle::kLine: break;
  }
  return " with lines lw " + number(series.line_width) + " dt " + std::to_string(st.dash) + " lc rgb " +
         gnuplotQuoted(st.color);
}

std::string keyEntry(const PlotSeries& series, const std::vector<std::string>& title) {
  std::string s = "keyentry";
  if (series.style == SeriesStyle::kPoints) {
    s += " with points pt " + std::to_string(series.point_type) + " ps " + number(series.point_size);
  } else if (series.style == SeriesStyle::kBand) {
    s += " with boxes fs transparent solid " + number(std::clamp(series.fill_opacity, 0.0, 1.0)) + " noborder";
  } else {
    s += " with lines lw " + number(series.line_width) + " dt " + std::to_string(std::max(series.dash, 1));
  }
  return s + " lc rgb " + gnuplotQuoted(series.color.empty() ? "#000000" : series.color) + " title " +
         gnuplotTitle(title);
}

// A wrapped legend title's first line, beside the series' sample.
std::vector<std::string> firstLine(const std::vector<std::string>& title) {
  return title.empty() ? title : std::vector<std::string>{title.front()};
}

// Its other lines, each a legend entry of its own without a sample: gnuplot gives every entry
// one line's height, so a title of several lines ("a\\nb") would run into the next entry.
std::string continuationLines(const std::vector<std::string>& title) {
  std::string s;
  for (std::size_t k = 1; k < title.size(); ++k)
    s += ", keyentry with lines lt nodraw title " + gnuplotTitle({title[k]});
  return s;
}

// titles[i]: series i's legend lines (empty: not in the legend).
std::string plotCommand(const PlotPanel& panel, std::size_t p, const std::vector<int>& palette,
                        const std::vector<std::vector<std::string>>& titles) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const PlotSeries& series = panel.series[i];
    if (i > 0) s += ", \\\n     ";
    if (series.x.empty()) {  // a legend entry only
      s += keyEntry(series, firstLine(titles[i])) + continuationLines(titles[i]);
      continue;
    }
    s += "$D" + std::to_string(p) + "_" + std::to_string(i) +
         (series.style == SeriesStyle::kBand ? " using 1:2:3" : " using 1:2");
    s += seriesStyle(series, palette[i]);
    s += titles[i].empty() ? " notitle" : " title " + gnuplotTitle(firstLine(titles[i])) + continuationLines(titles[i]);
  }
  return s + "\n";
}

// The legend's geometry on one terminal, in its units: entries wrapped to fit 40% of the
// width, the legend's width, each panel's legend height.
struct Legend {
  std::vector<std::vector<std::vector<std::string>>> titles;  // [panel][series] -> lines
  double width = 0.0;
  std::vector<double> heights;
};

constexpr double kKeyOffsetEm = 0.8;  // panel's right edge -> legend
constexpr double kSampleEm = 4.6;     // legend's left edge -> its text (samplen 3 + spacing)
constexpr double kKeyShare = 0.4;     // of the canvas width at most

Legend legendFor(const Figure& f, const Terminal& term) {
  Legend g;
  const double max_text_em = (kKeyShare * term.width) / term.em - kKeyOffsetEm - kSampleEm - 1.0;
  double widest = 0.0;
  for (const PlotPanel& panel : f.panels) {
    g.titles.emplace_back();
    double lines = 0;
    for (const PlotSeries& s : panel.series) {
      g.titles.back().push_back(s.title.empty() ? std::vector<std::string>{} : wrapLegendTitle(s.title, max_text_em));
      for (const std::string& l : g.titles.back().back()) widest = std::max(widest, textWidthEm(l));
      lines += static_cast<double>(g.titles.back().back().size());
    }
    g.heights.push_back(lines * term.line + 0.5 * term.line);
  }
  g.width = widest > 0.0 ? (kKeyOffsetEm + kSampleEm + widest + 1.0) * term.em : 2.0 * term.em;
  return g;
}

// The y axis of a linear panel: its ticks from the finite values of its series.
bool panelTicks(const PlotPanel& panel, double panel_height, const Terminal& term, AxisTicks* ticks) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : panel.series) {
    for (const std::vector<double>* v : {&s.y, &s.y2}) {
      for (double y : *v) {
        if (!std::isfinite(y) || (panel.log_y && !(y > 0.0))) continue;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
  }
  if (!(lo <= hi)) return false;
  if (panel.log_y && hi >= 10.0 * lo) return false;  // a decade or more: gnuplot's decades read distinct
  if (!panel.log_y) {
    const double pad = panel.y_pad * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  const int max_ticks = std::clamp(static_cast<int>(panel_height / (2.2 * term.line)), 2, 8);
  *ticks = linearTicks(lo, hi, max_ticks);
  if (panel.log_y && ticks->first <= 0.0) return false;
  return true;
}

std::string tickLabel(const AxisTicks& t, double v) {
  char text[48];
  std::snprintf(text, sizeof(text), t.format.c_str(), std::abs(v) < 1e-12 * t.step ? 0.0 : v);
  return text;
}

// The widest y tick label of the figure [em] (gnuplot's own ticks: "0.0001" assumed).
double widestTickEm(const Figure& f, const Terminal& term, double panel_height) {
  double widest = textWidthEm("0.0001");
  for (const PlotPanel& panel : f.panels) {
    AxisTicks t;
    if (f.equal_axes || !panelTicks(panel, panel_height, term, &t)) continue;
    for (double v = t.first; v <= t.last + 0.5 * t.step; v += t.step)
      widest = std::max(widest, textWidthEm(tickLabel(t, v)));
  }
  return widest;
}

// The set-up of panel p's y axis: log or linear, its range, ticks and tick format.
std::string yAxis(const Figure& f, const PlotPanel& panel, double panel_height, const Terminal& term) {
  std::string s = panel.log_y ? "set logscale y\n" : "unset logscale y\n";
  AxisTicks t;
  if (f.equal_axes || !panelTicks(panel, panel_height, term, &t)) {
    return s + "set autoscale y\nset ytics autofreq\nset format y '%g'\n";
  }
  s += "set yrange [" + number(t.first) + ":" + number(t.last) + "]\n";
  s += "set ytics " + number(t.first) + ", " + number(t.step) + ", " + number(t.last + 0.25 * t.step) + "\n";
  return s + "set format y " + gnuplotQuoted(t.format) + "\n";
}

// Screen fractions of the frame: the panels' common left and right edges, top and bottom.
struct Frame {
  double left = 0, right = 0, top = 0, bottom = 0, gap = 0, panel_h = 0;
};

Frame frameFor(const Figure& f, const Terminal& term, const Legend& legend) {
  Frame fr;
  const double line_h = term.line / term.height;
  fr.top = 1.0 - 2.2 * line_h;
  fr.bottom = 3.2 * line_h;
  fr.gap = 0.8 * line_h;
  const std::size_t n = f.panels.size();
  fr.panel_h = (fr.top - fr.bottom - fr.gap * static_cast<double>(n - 1)) / static_cast<double>(n);
  const double tick_em = widestTickEm(f, term, fr.panel_h * term.height);
  fr.left = (tick_em + 1.0) * term.em / term.width + 2.0 * line_h * term.height / term.width;
  fr.right = 1.0 - legend.width / term.width;
  return fr;
}

// The figure for one terminal. Panels share the left and right edges (fixed screen
// margins) so their time axes line up; the legend sits in the right margin.
std::string figureBody(const Figure& f, const Terminal& term) {
  const std::vector<std::vector<int>> palette = paletteIndices(f);
  const Legend legend = legendFor(f, term);
  const Frame fr = frameFor(f, term, legend);
  std::string s;
  s += "set multiplot title " + gnuplotQuoted(f.title) + "\n";
  s += "set grid\nset datafile missing 'NaN'\n";
  s += "set lmargin at screen " + fraction(fr.left) + "\n";
  if (f.equal_axes) {
    s += "set size ratio -1\n";  // gnuplot fits the equal-scale box inside the margins
    s += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";  // marks off the border
  }
  s += "set rmargin at screen " + fraction(fr.right) + "\n";
  const std::size_t n = f.panels.size();
  for (std::size_t p = 0; p < n; ++p) {
    const PlotPanel& panel = f.panels[p];
    const double hi = fr.top - static_cast<double>(p) * (fr.panel_h + fr.gap);
    s += "set tmargin at screen " + fraction(hi) + "\n";
    s += "set bmargin at screen " + fraction(hi - fr.panel_h) + "\n";
    // The panel's legend: its top-left corner right of the panel, level with its top.
    s += "set key at screen " + fraction(fr.right + kKeyOffsetEm * term.em / term.width) + ", screen " + fraction(hi) +
         " left top vertical Left reverse noopaque nobox samplen 3\n";
    s += "set ylabel " + gnuplotQuoted(panel.ylabel) + "\n";
    const bool last = p + 1 == n;
    s += last ? "set format x '%g'\nset xlabel " + gnuplotQuoted(f.xlabel) + "\n" : "set format x ''\nunset xlabel\n";
    s += yAxis(f, panel, fr.panel_h * term.height, term);
    s += plotCommand(panel, p, palette[p], legend.titles[p]);
  }
  s += "unset multiplot\nunset output\n";
  return s;
}

// The height (terminal units) at which every panel's legend fits beside it: a panel's legend
// may run into the gap below it, the last one's down to the canvas's bottom.
double heightForLegends(const Figure& f, const Terminal& term) {
  const Legend legend = legendFor(f, term);
  const std::size_t n = f.panels.size();
  double panel = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const double below = (p + 1 == n ? 3.2 : 0.8) * term.line;
    panel = std::max(panel, legend.heights[p] - below);
  }
  return (2.2 + 3.2 + 0.8 * static_cast<double>(n - 1)) * term.line + static_cast<double>(n) * panel;
}

Terminal pngTerminal(const std::string& png_path, int width, int height) {
  const std::string size = std::to_string(width) + "," + std::to_string(height);
  Terminal t;
  t.setup =
      "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
      "  set terminal pngcairo size " +
      size +
      " noenhanced font 'sans,11' linewidth 1.2\n"
      "} else {\n  set terminal png size " +
      size + " noenhanced\n}\nset output " + gnuplotQuoted(png_path) + "\n";
  t.width = width;
  t.height = height;
  t.em = 11.0 * 96.0 / 72.0;  // [px]
  t.line = 18.0;              // [px]
  return t;
}

// The vector copy is laid out for a page: the PNG's proportions at 6.5 in wide (a text
// width) with sans 9 pt; SVG where gnuplot has no cairo or where asked.
Terminal vectorTerminal(const std::string& pdf_path, const std::string& svg_path, int width, int height, bool svg) {
  Terminal t;
  t.width = 6.5 * 72.0;  // [pt]
  t.height = t.width * static_cast<double>(height) / static_cast<double>(width);
  const std::string page = number(t.width / 72.0) + "in," + number(t.height / 72.0) + "in";
  const std::string svg_setup = "set terminal svg size " + number(t.width) + "," + number(t.height) +
                                " noenhanced font 'sans,9' dynamic\n  set output " + gnuplotQuoted(svg_path) + "\n";
  t.setup = svg ? "  " + svg_setup
                : "if (strstrt(GPVAL_TERMINALS, 'pdfcairo') > 0) {\n  set terminal pdfcairo size " + page +
                      " noenhanced font 'sans,9' linewidth 1.0\n  set output " + gnuplotQuoted(pdf_path) +
                      "\n} else {\n  " + svg_setup + "}\n";
  t.em = 9.0;     // [pt]
  t.line = 12.5;  // [pt]
  return t;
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

double textWidthEm(const std::string& text) {
  // DejaVu Sans advance widths [em] of printable ASCII 32 .. 126.
  static constexpr double kWidth[95] = {
      0.318, 0.401, 0.460, 0.838, 0.636, 0.950, 0.780, 0.275, 0.390, 0.390, 0.500, 0.838, 0.318, 0.361, 0.318, 0.337,
      0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.337, 0.337, 0.838, 0.838, 0.838, 0.531,
      1.000, 0.684, 0.686, 0.698, 0.770, 0.632, 0.575, 0.775, 0.752, 0.295, 0.295, 0.656, 0.557, 0.863, 0.748, 0.787,
      0.603, 0.787, 0.695, 0.635, 0.611, 0.732, 0.684, 0.989, 0.685, 0.611, 0.685, 0.390, 0.337, 0.390, 0.838, 0.500,
      0.500, 0.613, 0.635, 0.550, 0.635, 0.615, 0.352, 0.635, 0.634, 0.278, 0.278, 0.579, 0.278, 0.974, 0.634, 0.612,
      0.635, 0.635, 0.411, 0.521, 0.392, 0.634, 0.592, 0.818, 0.592, 0.592, 0.525, 0.636, 0.337, 0.636, 0.838};
  double em = 0.0;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 32 && c < 127)
      em += kWidth[c - 32];
    else if (c >= 0xC0 || c < 32)
      em += 1.0;  // a multi-byte character's first byte (its others count nothing), or a control
  }
  return em;
}

namespace {

std::string trimRight(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// The longest prefix of `word` (at a character boundary, at least one character) within max_em.
std::size_t fittingPrefix(const std::string& word, double max_em) {
  std::size_t best = 0;
  for (std::size_t n = 1; n <= word.size(); ++n) {
    const bool boundary = n == word.size() || (static_cast<unsigned char>(word[n]) & 0xC0) != 0x80;
    if (!boundary) continue;
    if (best > 0 && textWidthEm(word.substr(0, n)) > max_em) break;
    best = n;
  }
  return best;
}

}  // namespace

std::vector<std::string> wrapLegendTitle(const std::string& title, double max_em) {
  if (textWidthEm(title) <= max_em || !(max_em > 1.0)) return {title};
  std::vector<std::string> words;  // each with its trailing space
  std::string w;
  for (const char c : title) {
    w += c;
    if (c == ' ') {
      words.push_back(w);
      w.clear();
    }
  }
  if (!w.empty()) words.push_back(w);
  std::vector<std::string> lines;
  std::string line;
  for (std::string word : words) {
    if (!line.empty() && textWidthEm(line + trimRight(word)) > max_em) {
      lines.push_back(trimRight(line));
      line.clear();
    }
    while (line.empty() && textWidthEm(trimRight(word)) > max_em) {  // a word longer than a line
      const std::size_t n = fittingPrefix(word, max_em);
      lines.push_back(word.substr(0, n));
      word = word.substr(n);
    }
    line += word;
  }
  if (!trimRight(line).empty()) lines.push_back(trimRight(line));
  return lines;
}

AxisTicks linearTicks(double lo, double hi, int max_ticks) {
  max_ticks = std::max(1, max_ticks);
  if (!(hi > lo)) {  // a constant: +-1% of it (+-1 at 0)
    const double d = lo != 0.0 ? 0.01 * std::abs(lo) : 1.0;
    lo -= d;
    hi += d;
  }
  const double raw = (hi - lo) / static_cast<double>(max_ticks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double mantissa = 10.0;
  for (const double c : {1.0, 2.0, 5.0}) {
    if (c * decade >= raw * (1.0 - 1e-9)) {
      mantissa = c;
      break;
    }
  }
  AxisTicks t;
  t.step = mantissa * decade;
  t.first = std::floor(lo / t.step + 1e-9) * t.step;
  t.last = std::ceil(hi / t.step - 1e-9) * t.step;
  if (!(t.last > t.first)) t.last = t.first + t.step;
  const int step_exp = static_cast<int>(std::floor(std::log10(t.step) + 1e-9));
  const double biggest = std::max(std::abs(t.first), std::abs(t.last));
  char format[16];
  if (biggest >= 1e6 || biggest < 1e-3) {  // 1.2345e-05: as many mantissa digits as the step needs
    const int digits = static_cast<int>(std::floor(std::log10(biggest) + 1e-9)) - step_exp;
    std::snprintf(format, sizeof(format), "%%.%de", std::max(0, digits));
  } else {
    std::snprintf(format, sizeof(format), "%%.%df", std::max(0, -step_exp));
  }
  t.format = format;
  return t;
}

CurveStyle paletteStyle(int i) {
  const int k = std::max(i, 0);
  return {kColors[k % 10], kDashes[(k / 10) % 4]};
}

int figureHeight(const Figure& f, const PlotOptions& o) {
  if (f.panels.empty() || o.width <= 0 || o.height <= 0) return o.height;
  const Terminal png = pngTerminal("", o.width, o.height);
  double needed = heightForLegends(f, png);  // [px]
  const double n = static_cast<double>(f.panels.size());
  needed = std::max(needed, (2.2 + 3.2 + 0.8 * (n - 1.0)) * png.line + n * f.min_panel_px);
  if (o.vector_copy) {
    const Terminal vec = vectorTerminal("", "", o.width, o.height, o.svg_copy);
    needed = std::max(needed, heightForLegends(f, vec) * png.width / vec.width);
  }
  return std::max(o.height, static_cast<int>(std::ceil(needed)));
}

std::string figureScript(const Figure& f, const std::string& png_path, const std::string& pdf_path,
                         const std::string& svg_path, const PlotOptions& o) {
  const int height = figureHeight(f, o);
  std::string s = dataBlocks(f);
  const Terminal png = pngTerminal(png_path, o.width, height);
  s += png.setup + figureBody(f, png);
  if (o.vector_copy) {
    const Terminal vec = vectorTerminal(pdf_path, svg_path, o.width, height, o.svg_copy);
    s += "reset\n" + vec.setup + figureBody(f, vec);
  }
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
