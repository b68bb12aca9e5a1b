// Moving targets with analytic position, velocity and acceleration (world frame, m, m/s,
// m/s^2) and orientation with analytic angular velocity (rad/s, world frame).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/choices.h"

namespace vmsim {

struct TargetState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // position [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // velocity [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // acceleration [m/s^2]
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // angular velocity [rad/s], world frame
};

struct Waypoint {
  double t = 0.0;  // [s], strictly increasing
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

// Everything that describes a target; which fields matter depends on `path`.
struct TargetSpec {
  TargetPath path = TargetPath::Circle;
  Eigen::Vector3d point{0.4, 0.0, 0.4};                // static/line: p(0); circle/figure8: centre
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // line [m/s]
  double radius = 0.1;                                 // circle [m]
  Eigen::Vector2d amplitude{0.1, 0.1};                 // figure8: along u and along v [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // circle/figure8 plane normal
  double period = 5.0;                                 // circle/figure8 [s] per loop
  double phase = 0.0;                                  // [rad]
  std::vector<Waypoint> waypoints;                     // timed, piecewise linear
  OrientationMode orientation = OrientationMode::Fixed;
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // fixed orientation, or offset on follow
};

// Whether a path repeats with target.period (circle, figure8).
bool periodic(TargetPath path);
// Whether the target never stands still (what orientation 'follow' needs): a line with a
// non-zero velocity, a circle or a figure8.
bool alwaysMoves(const TargetSpec& spec);

// Preconditions (the config layer checks them with the key's line; asserted here): a non-zero
// normal, period > 0 on a periodic path, waypoints (t increasing), follow on a path that
// always moves.
class Target {
 public:
  explicit Target(const TargetSpec& spec);
  TargetState at(double t) const;
  const TargetSpec& spec() const { return spec_; }

 private:
  void position(double t, TargetState* s) const;
  TargetSpec spec_;
  Eigen::Vector3d u_, v_, n_;  // orthonormal plane basis (circle/figure8)
  Eigen::Matrix3d R_offset_;
};

}  // namespace vmsim
