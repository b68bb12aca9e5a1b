// The run figures: one panel per unit, the units from summary.json's "columns" or the naming
// scheme, the log axis on the error panels only, and every figure as PNG + PDF.
#include "render/run_plots.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"
#include "tests/required_tools.h"

namespace vmsim::render {
namespace {

using testing::fileExists;
using testing::makeTempDir;
using testing::readPngRgb;

// A fake run log in the sim layer's format; columns deliberately not in the usual order,
// with an extra unknown column, to check selection by name. zeta_u is a hull surge speed
// (m/s), zeta_slide a prismatic joint (m/s by summary.json), zeta_joint1 a hinge (rad/s).
void writeFakeLog(const std::string& path, bool with_sigma = true, double decay = 1.5) {
  std::ofstream out(path);
  out << "t,extra_col,target_x,target_y,target_z,ee_x,ee_y,ee_z,pos_err,ori_err,"
         "zeta_u,zeta_joint1,zeta_slide,manipulability";
  if (with_sigma) out << ",sigma_min";
  out << "\n";
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    const double e = 0.5 * std::exp(-decay * t);
    out << t << ",7," << 0.5 + 0.1 * std::cos(t) << "," << 0.2 + 0.1 * std::sin(t) << "," << 0.4 << "," << 0.5 - e
        << ",0.2,0.4," << e << "," << 0.3 * e << "," << std::sin(t) << "," << e << "," << std::cos(3 * t) << ","
        << 0.05 + 0.01 * std::sin(t);
    if (with_sigma) out << "," << 0.02 + 0.005 * std::cos(t);
    out << "\n";
  }
}

void writeSummary(const std::string& dir) {
  std::ofstream(dir + "/summary.json")
      << R"({"task": "position", "columns": [{"name": "zeta_slide", "unit": "m/s", "meaning": "x"}]})";
}

TEST(RunFigures, OnePanelPerUnitWithTheUnitsOfTheColumns) {
  const std::string dir = makeTempDir();
  writeFakeLog(dir + "/log.csv");
  writeSummary(dir);
  EXPECT_EQ(columnUnit(dir, "zeta_slide"), "m/s");  // from summary.json
  EXPECT_EQ(columnUnit(dir, "zeta_u"), "m/s");      // naming scheme: hull surge
  EXPECT_EQ(columnUnit(dir, "zeta_joint1"), "rad/s");
  PlotOptions o;
  o.log_y = true;
  const auto figures = runFigures(dir, o);
  ASSERT_EQ(figures.size(), 4u);  // no stack, joints, vehicle or effort columns: the first four
  for (std::size_t i = 0; i < figures.size(); ++i) EXPECT_EQ(figures[i].first, runPlotNames()[i]);
  const Figure& error = figures[0].second;
  ASSERT_EQ(error.panels.size(), 2u);  // position [m], orientation [rad]
  EXPECT_EQ(error.panels[0].ylabel, "position error [m]");
  EXPECT_TRUE(error.panels[0].log_y);
  EXPECT_EQ(error.panels[1].ylabel, "orientation error [rad]");
  const Figure& vel = figures[1].second;
  ASSERT_EQ(vel.panels.size(), 2u);
  EXPECT_EQ(vel.panels[0].ylabel, "velocity [m/s]");
  ASSERT_EQ(vel.panels[0].series.size(), 2u);
  EXPECT_EQ(vel.panels[0].series[0].title, "zeta_u");
  EXPECT_EQ(vel.panels[0].series[1].title, "zeta_slide");
  EXPECT_EQ(vel.panels[1].ylabel, "velocity [rad/s]");
  ASSERT_EQ(vel.panels[1].series.size(), 1u);
  EXPECT_FALSE(vel.panels[1].log_y);
  EXPECT_EQ(figures[2].second.panels.size(), 2u);  // manipulability, sigma_min
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WriteRunPlots, WritesEveryFigureAsDecodablePngAndPdf) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  writeFakeLog(dir + "/log.csv");
  PlotOptions o;
  o.width = 640;
  o.height = 400;
  const std::vector<std::string> written = writeRunPlots(dir, o);
  EXPECT_EQ(written, std::vector<std::string>(runPlotNames().begin(), runPlotNames().begin() + 4));
  for (const std::string& name : written) {
    const testing::RgbImage img = readPngRgb(dir + "/" + name + ".png");
    EXPECT_EQ(img.width, 640) << name;
    EXPECT_EQ(img.height, 400) << name;
    long dark = 0, white = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
      if (img.rgb[i] < 80 && img.rgb[i + 1] < 80 && img.rgb[i + 2] < 80) ++dark;
      if (img.rgb[i] > 240 && img.rgb[i + 1] > 240 && img.rgb[i + 2] > 240) ++white;
    }
    EXPECT_GT(dark, 500) << name;
    EXPECT_GT(white, 640 * 400 / 2) << name;
    EXPECT_TRUE(fileExists(dir + "/" + name + ".pdf")) << name;
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WriteRunPlots, MissingColumnIsNamedInTheError) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  writeFakeLog(dir + "/log.csv", /*with_sigma=*/false);
  try {
    writeRunPlots(dir);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sigma_min"), std::string::npos) << what;
    EXPECT_NE(what.find(dir + "/log.csv"), std::string::npos) << what;
  }
  EXPECT_FALSE(fileExists(dir + "/manipulability.png"));
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WriteRunPlots, MissingLogIsAClearError) {
  try {
    writeRunPlots("/nonexistent_dir_vmsim/run1");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_vmsim/run1/log.csv"), std::string::npos) << e.what();
  }
}

TEST(WriteErrorOverlayPlot, OverlaysSeveralRunsInOnePng) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  writeFakeLog(dir + "/a.csv", true, 1.0);
  writeFakeLog(dir + "/b.csv", true, 3.0);
  PlotOptions o;
  o.width = 500;
  o.height = 300;
  writeErrorOverlayPlot({{"K=1", dir + "/a.csv"}, {"K=3", dir + "/b.csv"}}, dir + "/overlay.png", o);
  const testing::RgbImage img = readPngRgb(dir + "/overlay.png");
  EXPECT_EQ(img.width, 500);
  EXPECT_EQ(img.height, 300);
  EXPECT_THROW(writeErrorOverlayPlot({{"x", dir + "/missing.csv"}}, dir + "/o2.png"), std::runtime_error);
  EXPECT_FALSE(fileExists(dir + "/o2.png"));
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace vmsim::render
