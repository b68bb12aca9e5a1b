// How far the geoms of an arm can move when its joints move, in every configuration: for each
// controlled joint i an upper bound R_i on the speed of any point of any geom the joint carries
// per unit of its own speed (m/rad for a hinge: the point's distance from the axis; 1 for a
// slide), so that a joint motion dq moves every such point by at most sum_i R_i |dq_i|.
// Configuration-independent: from the model's fixed offsets (body_pos, jnt_pos, geom_pos) and
// the geoms' bounding spheres (geom_rbound); a hinge below another joint moves its body's origin
// by at most twice its anchor's offset.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

namespace vmsim {

// R_i for each joint of arm_joints (hinge or slide), [m/rad | m/m]; empty where no bound holds
// (a slide joint without a range, a ball or free joint, below one of them).
std::vector<double> armJointReach(const mjModel* m, const std::vector<int>& arm_joints);

}  // namespace vmsim
