#include "render/plots.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"
#include "tests/required_tools.h"

namespace vmsim::render {
namespace {

using testing::fileExists;
using testing::makeTempDir;
using testing::readPngRgb;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(PaletteStyle, FortyCurvesHaveFortyDistinctColourDashPairs) {
  std::set<std::pair<std::string, int>> seen;
  for (int i = 0; i < 40; ++i) {
    const CurveStyle s = paletteStyle(i);
    EXPECT_EQ(s.color.size(), 7u) << s.color;
    seen.insert({s.color, s.dash});
  }
  EXPECT_EQ(seen.size(), 40u);
  // Neighbours differ in colour (the colour cycles fastest).
  for (int i = 0; i + 1 < 40; ++i) EXPECT_NE(paletteStyle(i).color, paletteStyle(i + 1).color) << i;
}

Figure twoPanels() {
  Figure f;
  f.title = "test";
  f.xlabel = "time [s]";
  f.panels.push_back({"a [m]", true, {curve("first", {0, 1, 2}, {1, 0.1, 0.01})}});
  f.panels.push_back({"b [rad]", false, {curve("second", {0, 1, 2}, {0, 1, 0})}});
  return f;
}

TEST(WriteFigure, WritesThePngOfTheSizeAndAPdfCopy) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  PlotOptions o;
  o.width = 640;
  o.height = 400;
  const FigureFiles files = writeFigure(twoPanels(), dir + "/f.png", o);
  EXPECT_EQ(files.png, dir + "/f.png");
  const testing::RgbImage img = readPngRgb(files.png);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 400);
  ASSERT_EQ(files.vector, dir + "/f.pdf");  // gnuplot with cairo (scripts/install-deps.sh)
  EXPECT_EQ(readBytes(files.vector).rfind("%PDF-", 0), 0u);
  // Nothing but the two outputs is left in the directory.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 2);
  std::system(("rm -rf '" + dir + "'").c_str());
}

// The layout rules in the script: the legend in the right margin, outside the panels; each
// panel its own y axis; the log axis only where asked; both terminals.
TEST(FigureScript, LegendOutsideOnePlotPerPanelLogWhereAsked) {
  PlotOptions o;
  const std::string s = figureScript(twoPanels(), "/x/f.png", "/x/f.pdf", "/x/f.svg", o);
  // The key's left edge (screen x) lies right of the panels' right edge.
  const std::size_t k = s.find("set key at screen "), r = s.find("set rmargin at screen ");
  ASSERT_NE(k, std::string::npos);
  ASSERT_NE(r, std::string::npos);
  EXPECT_GT(std::stod(s.substr(k + 18)), std::stod(s.substr(r + 22)));
  EXPECT_NE(s.find("pngcairo"), std::string::npos);
  EXPECT_NE(s.find("pdfcairo"), std::string::npos);
  std::size_t plots = 0;
  for (std::size_t at = s.find("\nplot "); at != std::string::npos; at = s.find("\nplot ", at + 1)) ++plots;
  EXPECT_EQ(plots, 4u);  // 2 panels x 2 terminals
  const std::size_t a = s.find("set ylabel 'a [m]'"), b = s.find("set ylabel 'b [rad]'");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_NE(s.substr(a, b - a).find("set logscale y"), std::string::npos);
  EXPECT_NE(s.substr(b, s.find("plot", b) - b).find("unset logscale y"), std::string::npos);
  // Non-positive values are dropped on the log axis (0.01 kept, as numbers).
  EXPECT_NE(s.find("2 0.01\n"), std::string::npos);
}

// The y tick labels of an SVG gnuplot wrote: the texts right-aligned at the left axis.
std::vector<std::string> svgYTickLabels(const std::string& svg) {
  std::vector<std::string> labels;
  const std::string anchor = "text-anchor=\"end\">";
  for (std::size_t at = svg.find(anchor); at != std::string::npos; at = svg.find(anchor, at + 1)) {
    const std::size_t open = svg.find("<text>", at), close = svg.find("</text>", at);
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    labels.push_back(svg.substr(open + 6, close - open - 6));
  }
  return labels;
}

TEST(LinearTicks, ANearConstantSeriesGetsDistinctLabelsThatCoverIt) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {1.1173900, 1.1173905}, {1.11739, 1.11739}, {0.0, 0.0}, {-3e-9, 2e-9}, {1234567.0, 1234567.4}, {0, 0.75}}) {
    const AxisTicks t = linearTicks(lo, hi, 5);
    EXPECT_LE(t.first, lo) << lo;
    EXPECT_GE(t.last, hi) << hi;
    std::set<std::string> seen;
    int n = 0;
    for (double v = t.first; v <= t.last + 0.5 * t.step; v += t.step, ++n) {
      char text[48];
      std::snprintf(text, sizeof(text), t.format.c_str(), v);
      EXPECT_TRUE(seen.insert(text).second) << lo << " .. " << hi << ": '" << text << "' twice (" << t.format << ")";
    }
    EXPECT_GE(n, 2);
    EXPECT_LE(n, 7);
  }
}

// What gnuplot draws: the axis of a series that varies in its 7th digit reads distinct
// labels at every tick (the old '%g' wrote 1.11739 at each).
TEST(WriteFigure, EveryYAxisOfANearConstantSeriesHasDistinctTickLabels) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  Figure f;
  f.title = "near constant";
  f.xlabel = "time [s]";
  f.panels.push_back(
      {"sigma_min(J)", false, {curve("sigma", {0, 1, 2, 3}, {1.1173900, 1.1173902, 1.1173905, 1.1173901})}});
  f.panels.push_back({"constant", false, {curve("c", {0, 1, 2, 3}, {2.5, 2.5, 2.5, 2.5})}});
  f.panels.push_back({"error [m]", true, {curve("e", {0, 1, 2, 3}, {4.00001e-3, 4.00002e-3, 4.00004e-3, 4.00003e-3})}});
  PlotOptions o;
  o.svg_copy = true;
  const FigureFiles files = writeFigure(f, dir + "/f.png", o);
  ASSERT_EQ(files.vector, dir + "/f.svg");
  const std::vector<std::string> labels = svgYTickLabels(readBytes(files.vector));
  ASSERT_GE(labels.size(), 6u);
  // Three axes, each with its own labels: count the repeats within one axis run.
  std::set<std::string> seen;
  for (const std::string& l : labels) EXPECT_TRUE(seen.insert(l).second) << "'" << l << "' twice";
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WrapLegendTitle, BreaksAtCommasAndSpacesAndCutsLongWords) {
  EXPECT_EQ(wrapLegendTitle("short", 20), std::vector<std::string>{"short"});
  const std::vector<std::string> lines = wrapLegendTitle("#12 feedforward=true, gain=10, method=dls", 10);
  ASSERT_GE(lines.size(), 3u);
  for (const std::string& l : lines) EXPECT_LE(textWidthEm(l), 10.0) << l;
  std::string joined;
  for (const std::string& l : lines) joined += (joined.empty() ? "" : " ") + l;
  EXPECT_EQ(joined, "#12 feedforward=true, gain=10, method=dls");
  for (const std::string& l : wrapLegendTitle(std::string(60, 'W'), 10)) EXPECT_LE(textWidthEm(l), 10.0);
  EXPECT_NEAR(textWidthEm("WWWWWWWWWW"), 9.89, 1e-9);  // DejaVu Sans' W is 0.989 em
}

// Wrapped legend titles: each line of each entry drawn on a line of its own, none over the
// next entry's (gnuplot spaces entries one line apart whatever their title holds). The rows
// of ink right of the panel form one band per legend line.
TEST(WriteFigure, WrappedLegendLinesDoNotOverlapTheNextEntry) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  Figure f;
  f.title = "Three runs";
  f.xlabel = "time [s]";
  f.panels.push_back({"position error [m]", false, {}});
  for (int i = 0; i < 3; ++i) {
    const std::string label = "#" + std::to_string(i) + " gain=" + std::to_string(i + 1) + ", method=dls";
    f.panels[0].series.push_back(curve(label, {0, 1, 2}, {1.0 * i, 0.5 * i, 0.1 * i}));
  }
  PlotOptions o;
  o.width = 520;
  o.height = 360;
  const FigureFiles files = writeFigure(f, dir + "/wrapped.png", o);
  const testing::RgbImage img = readPngRgb(files.png);
  auto dark = [&](int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return p[0] < 120 && p[1] < 120 && p[2] < 120;  // the legend's black text, not the curves' colours
  };
  int border = img.width - 1;  // the panel's right border: the rightmost column dark over 30% of the height
  for (; border > 0; --border) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) n += dark(border, y) ? 1 : 0;
    if (n > 0.3 * img.height) break;
  }
  ASSERT_LT(border, img.width - 40);
  int bands = 0;
  bool in_band = false;
  for (int y = 0; y < img.height; ++y) {
    bool ink = false;
    for (int x = border + 12; x < img.width && !ink; ++x) ink = dark(x, y);  // past the last x tick label
    if (ink && !in_band) ++bands;
    in_band = ink;
  }
  EXPECT_EQ(bands, 6) << "3 entries of 2 lines each";
  std::system(("rm -rf '" + dir + "'").c_str());
}

// The sweep overlay's legend: 20 runs with labels longer than the canvas's share for the
// legend stay inside the PNG (no ink in its last columns or rows).
TEST(WriteFigure, ALegendOfTwentyLongLabelsFitsTheCanvas) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  Figure f;
  f.title = "Position error, 20 runs";
  f.xlabel = "time [s]";
  f.panels.push_back({"position error [m]", false, {}});
  for (int i = 0; i < 20; ++i) {
    const std::string label = "#" + std::to_string(i) + " gain=[" + std::to_string(i) +
                              ", 2, 3, 4, 5, 6, 7], feedforward=WWWWWWWW, method=dls, damping=0.0" + std::to_string(i) +
                              ", weights=MMMMMMMMMMMMMMMMMM";
    f.panels[0].series.push_back(curve(label, {0, 1, 2}, {1.0 * i, 0.5 * i, 0.1 * i}));
  }
  PlotOptions o;
  o.width = 1200;
  o.height = 700;
  o.svg_copy = true;
  const FigureFiles files = writeFigure(f, dir + "/overlay.png", o);
  const testing::RgbImage img = readPngRgb(files.png);
  EXPECT_EQ(img.width, 1200);
  EXPECT_GE(img.height, 700);
  auto ink = [&](int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return p[0] < 160 || p[1] < 160 || p[2] < 160;
  };
  long edge = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = img.width - 4; x < img.width; ++x) edge += ink(x, y) ? 1 : 0;
  }
  for (int x = 0; x < img.width; ++x) {
    for (int y = img.height - 3; y < img.height; ++y) edge += ink(x, y) ? 1 : 0;
  }
  EXPECT_EQ(edge, 0) << "legend text reaches the canvas's edge";
  // Every entry's first characters are drawn right of the panel (the legend is there).
  long legend_ink = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = img.width / 2; x < img.width; ++x) legend_ink += ink(x, y) ? 1 : 0;
  }
  EXPECT_GT(legend_ink, 2000);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WriteFigure, MissingGnuplotIsAClearError) {
  const std::string dir = makeTempDir();
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "", 1);
  Figure plot;
  plot.panels.push_back({"y", false, {curve("y", {0, 1}, {0, 1})}});
  std::string what;
  try {
    writeFigure(plot, dir + "/p.png");
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(what.find("gnuplot"), std::string::npos) << what;
  EXPECT_FALSE(fileExists(dir + "/p.png"));
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace vmsim::render
