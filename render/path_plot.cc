#include "render/path_plot.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "sim/log/run_log.h"

namespace vmsim::render {
namespace {

constexpr const char* kWorkspaceGrey = "#8c8c8c";
constexpr const char* kTargetGrey = "#555555";

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

// What a run contributes to the figure.
struct RunPath {
  std::string label;
  std::vector<Eigen::Vector3d> ee, target, vehicle;
  bool planar_task = false;
  bool has_workspace = false;
  Eigen::Vector3d ws_center = Eigen::Vector3d::Zero();
  double ws_inner = 0, ws_outer = 0;
};

std::vector<Eigen::Vector3d> points(const CsvLog& log, const std::string& prefix) {
  const std::vector<double>& x = log.column(prefix + "x");
  const std::vector<double>& y = log.column(prefix + "y");
  const std::vector<double>& z = log.column(prefix + "z");
  std::vector<Eigen::Vector3d> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = {x[i], y[i], z[i]};
  return p;
}

RunPath readRunPath(const std::string& label, const std::string& run_dir) {
  RunPath r;
  r.label = label;
  const CsvLog log = readCsvLog(runFile(run_dir, "log.csv"));
  if (log.rows() == 0) throw std::runtime_error("'" + log.path + "': no rows to draw the path from");
  r.ee = points(log, "ee_");
  r.target = points(log, "target_");
  if (log.has("vehicle_x")) r.vehicle = points(log, "vehicle_");
  std::ifstream in(runFile(run_dir, "summary.json"));
  if (in) {
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (j.is_object()) {
      r.planar_task = j.value("task", "") == "planar";
      const auto ws = j.find("workspace");
      if (ws != j.end() && ws->is_object() && ws->contains("center") && (*ws)["center"].size() == 3) {
        r.has_workspace = true;
        for (int a = 0; a < 3; ++a) r.ws_center[a] = (*ws)["center"][static_cast<std::size_t>(a)].get<double>();
        r.ws_inner = ws->value("inner_radius_m", 0.0);
        r.ws_outer = ws->value("outer_radius_m", 0.0);
      }
    }
  }
  return r;
}

void addCurve(PlotPanel& panel, const PathPlane& plane, const std::vector<Eigen::Vector3d>& pts, PlotSeries s) {
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector2d q = plane.project(p);
    s.x.push_back(q.x());
    s.y.push_back(q.y());
  }
  panel.series.push_back(std::move(s));
}

bool isStatic(const std::vector<Eigen::Vector3d>& pts) {
  for (const Eigen::Vector3d& p : pts) {
    if ((p - pts.front()).norm() > 1e-9) return false;
  }
  return true;
}

PlotSeries marker(int palette, const std::string& color, int point_type) {
  PlotSeries s;
  s.style = SeriesStyle::kPoints;
  s.palette_index = palette;
  s.color = color;
  s.point_type = point_type;
  s.point_size = 1.8;
  return s;
}

PlotSeries legendEntry(const std::string& title, SeriesStyle style, int point_type, int dash,
                       const std::string& color = "#000000") {
  PlotSeries s;
  s.title = title;
  s.style = style;
  s.point_type = point_type;
  s.point_size = 1.8;
  s.dash = dash;
  s.color = color;
  return s;
}

Figure pathFigure(const std::vector<RunPath>& runs) {
  std::vector<Eigen::Vector3d> targets;
  bool planar = true;
  for (const RunPath& r : runs) {
    targets.insert(targets.end(), r.target.begin(), r.target.end());
    planar = planar && r.planar_task;
  }
  const PathPlane plane = choosePathPlane(targets, planar);
  Figure fig;
  fig.equal_axes = true;
  fig.title = runs.size() == 1 ? "End-effector path" : "End-effector paths, " + std::to_string(runs.size()) + " runs";
  fig.title += plane.top_view ? " (top view)" : " (plane of the target's motion)";
  fig.xlabel = plane.top_view ? "x [m]" : "u [m] (world x in the plane)";
  fig.panels.push_back({plane.top_view ? "y [m]" : "v [m] (n x u)", false, {}});
  PlotPanel& panel = fig.panels.back();

  // The workspace annulus of the first run that reports one (one arm in a sweep).
  for (const RunPath& r : runs) {
    if (!r.has_workspace || !plane.top_view) continue;
    for (const double radius : {r.ws_outer, r.ws_inner}) {
      if (!(radius > 0.0)) continue;
      std::vector<Eigen::Vector3d> circle;
      for (int k = 0; k <= 360; ++k) {
        const double a = 2.0 * M_PI * k / 360.0;
        circle.push_back(r.ws_center + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
      }
      PlotSeries s;
      s.title = radius == r.ws_outer ? "workspace r = " + fmt(r.ws_inner) + " .. " + fmt(r.ws_outer) + " m" : "";
      s.color = kWorkspaceGrey;
      s.line_width = 1.5;
      addCurve(panel, plane, circle, s);
    }
    break;
  }
  const bool single = runs.size() == 1;
  bool any_vehicle = false, any_moving_target = false, any_static_target = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunPath& r = runs[i];
    const int pi = static_cast<int>(i);
    PlotSeries path;
    path.title = single ? "end effector" : r.label;
    path.palette_index = pi;
    addCurve(panel, plane, r.ee, path);
    // Target: its path (or its point) over the end effector's, in grey for one run, in the
    // run's colour in a sweep.
    const bool fixed = isStatic(r.target);
    any_static_target = any_static_target || fixed;
    any_moving_target = any_moving_target || !fixed;
    if (fixed) {
      PlotSeries s = marker(single ? -1 : pi, single ? kTargetGrey : "", 3);
      s.point_size = 2.5;
      addCurve(panel, plane, {r.target.front()}, s);
    } else {
      PlotSeries s;
      s.palette_index = single ? -1 : pi;
      s.color = single ? kTargetGrey : "";
      s.dash = 2;
      s.line_width = 1.5;
      addCurve(panel, plane, r.target, s);
    }
    if (!r.vehicle.empty()) {
      any_vehicle = true;
      PlotSeries s;
      s.palette_index = single ? -1 : pi;
      s.color = single ? "#000000" : "";
      s.dash = 3;
      s.line_width = 2.5;
      addCurve(panel, plane, r.vehicle, s);
    }
    addCurve(panel, plane, {r.ee.front()}, marker(pi, "", 7));
    addCurve(panel, plane, {r.ee.back()}, marker(pi, "", 2));
  }
  if (any_moving_target) panel.series.push_back(legendEntry("target path", SeriesStyle::kLine, 0, 2, kTargetGrey));
  if (any_static_target) panel.series.push_back(legendEntry("target", SeriesStyle::kPoints, 3, 0, kTargetGrey));
  if (any_vehicle) panel.series.push_back(legendEntry("vehicle track", SeriesStyle::kLine, 0, 3));
  panel.series.push_back(legendEntry("start", SeriesStyle::kPoints, 7, 0));
  panel.series.push_back(legendEntry("end", SeriesStyle::kPoints, 2, 0));
  return fig;
}

}  // namespace

PathPlane choosePathPlane(const std::vector<Eigen::Vector3d>& targets, bool planar_task) {
  PathPlane plane;
  if (planar_task || targets.size() < 3) return plane;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : targets) mean += p;
  mean /= static_cast<double>(targets.size());
  Eigen::MatrixXd centred(static_cast<Eigen::Index>(targets.size()), 3);
  for (std::size_t i = 0; i < targets.size(); ++i)
    centred.row(static_cast<Eigen::Index>(i)) = (targets[i] - mean).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
  const Eigen::Vector3d s = svd.singularValues();
  // A point or a line spans no plane; a path in a horizontal plane is seen from the top.
  if (!(s[1] > 1e-6 * std::max(1.0, s[0]))) return plane;
  Eigen::Vector3d n = svd.matrixV().col(2).normalized();
  if (n.z() < 0) n = -n;
  if (n.z() > 1.0 - 1e-6) return plane;
  Eigen::Vector3d ref = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  plane.top_view = false;
  plane.origin = mean;
  plane.axis_u = (ref - ref.dot(n) * n).normalized();
  plane.axis_v = n.cross(plane.axis_u);
  return plane;
}

Figure pathFigure(const std::vector<std::pair<std::string, std::string>>& runs) {
  if (runs.empty()) throw std::runtime_error("path plot: no runs given");
  std::vector<RunPath> paths;
  for (const auto& [label, dir] : runs) paths.push_back(readRunPath(label, dir));
  return pathFigure(paths);
}

void writePathPlot(const std::string& run_dir, const PlotOptions& o) {
  writeFigure(pathFigure({{"", run_dir}}), runFile(run_dir, "path.png"), o);
}

void writePathOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                          const PlotOptions& o) {
  writeFigure(pathFigure(runs), out_png, o);
}

}  // namespace vmsim::render
