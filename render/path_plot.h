// The path figure (path.png + vector copy): the end-effector path and the target's path
// in the task plane, start (filled circle) and end (cross) marked; with a vehicle its track
// (vehicle_x, vehicle_y); for an arm whose summary.json holds a "workspace" (planar arm of
// revolute joints about z) the reachable annulus r_in .. r_out (|a1 - a2| .. a1 + a2 for the
// 2-link arm). The plane:
//   - planar task, or a target whose path is a point or a line, or lies in a horizontal
//     plane: the top view, x to the right, y up (world frame, [m]);
//   - otherwise the plane of the target's motion (least-squares fit of its path): origin
//     at the mean target position, u = world x projected into the plane (world y where x is
//     nearly normal to it), v = n x u, n the normal with n_z >= 0.
// A sweep overlays the paths of several runs in one figure, in the plane chosen from all
// their targets.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "render/plots.h"

namespace vmsim::render {

// The projection onto the figure's plane: (u, v) = (axis_u . (p - origin), axis_v . (p - origin)).
struct PathPlane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitY();
  bool top_view = true;
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {axis_u.dot(p - origin), axis_v.dot(p - origin)}; }
};

// The plane for target positions `targets` (world, [m]) as described above.
PathPlane choosePathPlane(const std::vector<Eigen::Vector3d>& targets, bool planar_task);

// The figure of the runs {(legend label, run directory), ...} (one run: its label is unused).
Figure pathFigure(const std::vector<std::pair<std::string, std::string>>& runs);

// <run_dir>/path.png (+ .pdf/.svg) from <run_dir>/log.csv and summary.json.
void writePathPlot(const std::string& run_dir, const PlotOptions& options = {});

// One figure with the paths of several runs: runs = {(legend label, run directory), ...}.
void writePathOverlayPlot(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& out_png,
                          const PlotOptions& options = {});

}  // namespace vmsim::render
