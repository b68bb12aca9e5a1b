// The ranges of a MuJoCo model's joints as plain numbers for core/ (core/control/joint_ranges.h):
// a joint with jnt_limited set (limited="true", a default class, or autolimits with a range)
// has [jnt_range[0], jnt_range[1]] (rad for hinges, m for slides); others are unlimited.
// Also the joint kinds (hinge: revolute) that the manipulability gradient needs.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "core/control/joint_ranges.h"

namespace vmsim {

JointRanges modelJointRanges(const mjModel* m, const std::vector<int>& joint_ids);
std::vector<bool> modelJointIsHinge(const mjModel* m, const std::vector<int>& joint_ids);

}  // namespace vmsim
