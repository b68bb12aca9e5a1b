// The path figure: the plane it is drawn in, distances kept by the projection, the
// workspace annulus and the marks.
#include "render/path_plot.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

using testing::makeTempDir;

std::vector<Eigen::Vector3d> circle(const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                    double r) {
  std::vector<Eigen::Vector3d> p;
  for (int k = 0; k < 100; ++k) {
    const double a = 2 * M_PI * k / 100.0;
    p.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
  }
  return p;
}

TEST(ChoosePathPlane, TopViewForPlanarTasksPointsLinesAndHorizontalCircles) {
  const Eigen::Vector3d c(0.4, 0.1, 0.5);
  EXPECT_TRUE(choosePathPlane(circle(c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 0.2), true).top_view);
  EXPECT_TRUE(choosePathPlane(std::vector<Eigen::Vector3d>(10, c), false).top_view);
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k < 10; ++k) line.push_back(c + 0.1 * k * Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(choosePathPlane(line, false).top_view);
  const PathPlane flat = choosePathPlane(circle(c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.2), false);
  EXPECT_TRUE(flat.top_view);
  EXPECT_EQ(flat.project(Eigen::Vector3d(1, 2, 3)), Eigen::Vector2d(1, 2));
}

TEST(ChoosePathPlane, TiltedCircleIsDrawnInItsPlaneWithItsTrueRadius) {
  const Eigen::Vector3d n = Eigen::Vector3d(0, -1, 1).normalized();  // 45 deg about x
  const Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = n.cross(u);
  const Eigen::Vector3d c(1.0, 0.2, -0.5);
  const PathPlane plane = choosePathPlane(circle(c, u, v, 0.3), false);
  ASSERT_FALSE(plane.top_view);
  EXPECT_NEAR(plane.axis_u.dot(n), 0.0, 1e-9);
  EXPECT_NEAR(plane.axis_v.dot(n), 0.0, 1e-9);
  EXPECT_NEAR((plane.axis_u - u).norm(), 0.0, 1e-9);     // world x lies in this plane
  EXPECT_GT(plane.axis_u.cross(plane.axis_v).z(), 0.0);  // normal up
  for (const Eigen::Vector3d& p : circle(c, u, v, 0.3)) EXPECT_NEAR(plane.project(p).norm(), 0.3, 1e-9);
}

TEST(PathFigure, PlanarArmShowsTheWorkspaceAnnulusPathsAndMarks) {
  const std::string dir = makeTempDir();
  {
    std::ofstream log(dir + "/log.csv");
    log << "t,target_x,target_y,target_z,ee_x,ee_y,ee_z\n";
    for (int k = 0; k <= 50; ++k) log << 0.1 * k << ",2.2,0.7,0," << 1.0 + 0.01 * k << "," << 0.5 + 0.002 * k << ",0\n";
    std::ofstream(dir + "/summary.json")
        << R"({"task": "planar", "workspace": {"center": [0, 0, 0], "inner_radius_m": 0.25, "outer_radius_m": 1.75}})";
  }
  const Figure f = pathFigure({{"", dir}});
  EXPECT_TRUE(f.equal_axes);
  ASSERT_EQ(f.panels.size(), 1u);
  std::vector<double> radii;
  bool start = false, end = false, target = false;
  for (const PlotSeries& s : f.panels[0].series) {
    if (s.x.size() == 361) radii.push_back(std::hypot(s.x[90], s.y[90]));  // a workspace circle
    if (s.style == SeriesStyle::kPoints && s.x.size() == 1) {
      start = start || (s.point_type == 7 && std::abs(s.x[0] - 1.0) < 1e-12);
      end = end || (s.point_type == 2 && std::abs(s.x[0] - 1.5) < 1e-12);
      target = target || (std::abs(s.x[0] - 2.2) < 1e-12 && std::abs(s.y[0] - 0.7) < 1e-12);
    }
  }
  ASSERT_EQ(radii.size(), 2u);
  EXPECT_NEAR(radii[0], 1.75, 1e-12);
  EXPECT_NEAR(radii[1], 0.25, 1e-12);
  EXPECT_TRUE(start);
  EXPECT_TRUE(end);
  EXPECT_TRUE(target);
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace vmsim::render
