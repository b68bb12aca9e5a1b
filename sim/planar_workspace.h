// The reachable workspace of a planar arm in the xy plane, for the path figure: an arm of n
// revolute joints whose axes are all parallel to world z, on a fixed base, reaches the annulus
//   r_out = l_1 + ... + l_n,   r_in = max(0, 2 max_i l_i - r_out)
// around its first joint (joint limits ignored), l_i the in-plane distance from joint i to
// joint i+1 (the last: to the end-effector site). For the seeds' 2-link arm: |a1 - a2| .. a1 + a2.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sim/plant.h"

namespace vmsim {

struct PlanarWorkspace {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // world [m]: the first joint's anchor
  double inner_radius = 0;                           // [m]
  double outer_radius = 0;                           // [m]
};

// The annulus at the plant's current pose; none when the plant has a vehicle, a prismatic
// (or ball/free) arm joint, or a joint axis not parallel to world z.
std::optional<PlanarWorkspace> planarWorkspace(const Plant& plant);

}  // namespace vmsim
