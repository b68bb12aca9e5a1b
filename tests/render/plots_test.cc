#include "render/plots.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>

#include "tests/required_tools.h"

#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

using testing::fileExists;
using testing::makeTempDir;
using testing::readPngRgb;

// A fake run log in the sim layer's format; columns deliberately not in the usual order,
// with an extra unknown column, to check selection by name.
void writeFakeLog(const std::string& path, bool with_sigma = true, double decay = 1.5) {
  std::ofstream out(path);
  out << "t,extra_col,target_x,target_y,target_z,ee_x,ee_y,ee_z,pos_err,ori_err,"
         "q_vehicle_x,q_joint1,zeta_vehicle_x,zeta_joint1,zeta_joint2,manipulability";
  if (with_sigma) out << ",sigma_min";
  out << "\n";
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    const double e = 0.5 * std::exp(-decay * t);
    out << t << ",7," << 0.5 << "," << 0.2 << "," << 0.4 << "," << 0.5 - e << ",0.2,0.4,"
        << e << "," << 0.3 * e << "," << 0.1 * t << "," << std::sin(t) << "," << e << ","
        << std::cos(3 * t) << "," << -0.5 * e << "," << 0.05 + 0.01 * std::sin(t);
    if (with_sigma) out << "," << 0.02 + 0.005 * std::cos(t);
    out << "\n";
  }
}

TEST(WriteRunPlots, WritesThreeDecodablePngsOfTheRequestedSize) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string dir = makeTempDir();
  writeFakeLog(dir + "/log.csv");
  PlotOptions o;
  o.width = 640;
  o.height = 400;
  o.log_error = true;
  writeRunPlots(dir, o);
  for (const char* name : {"error_norm.png", "velocities.png", "manipulability.png"}) {
    const testing::RgbImage img = readPngRgb(dir + "/" + name);
    EXPECT_EQ(img.width, 640) << name;
    EXPECT_EQ(img.height, 400) << name;
    // Not blank: a white background with dark axes/text and coloured curves.
    long dark = 0, white = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
      if (img.rgb[i] < 80 && img.rgb[i + 1] < 80 && img.rgb[i + 2] < 80) ++dark;
      if (img.rgb[i] > 240 && img.rgb[i + 1] > 240 && img.rgb[i + 2] > 240) ++white;
    }
    EXPECT_GT(dark, 500) << name;
    EXPECT_GT(white, 640 * 400 / 2) << name;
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
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_vmsim/run1/log.csv"),
              std::string::npos) << e.what();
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
  writeErrorOverlayPlot({{"K=1", dir + "/a.csv"}, {"K=3", dir + "/b.csv"}},
                        dir + "/overlay.png", o);
  const testing::RgbImage img = readPngRgb(dir + "/overlay.png");
  EXPECT_EQ(img.width, 500);
  EXPECT_EQ(img.height, 300);
  EXPECT_THROW(writeErrorOverlayPlot({{"x", dir + "/missing.csv"}}, dir + "/o2.png"),
               std::runtime_error);
  EXPECT_FALSE(fileExists(dir + "/o2.png"));
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(WriteLinePlot, MissingGnuplotIsAClearError) {
  const std::string dir = makeTempDir();
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "", 1);
  LinePlot plot;
  plot.series.push_back({"y", {0, 1}, {0, 1}, false});
  std::string what;
  try {
    writeLinePlot(plot, dir + "/p.png");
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
