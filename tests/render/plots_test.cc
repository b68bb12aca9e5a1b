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
