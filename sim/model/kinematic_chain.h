// The kinematic chain a model's end effector hangs from: the hinge and slide joints on the
// path of bodies from a root body (the world, or the vehicle body) down to the end
// effector's body, in chain order (root first; within a body, MJCF order). Joints off that
// path (gripper fingers, wheels, a second arm) are not part of it.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace vmsim {

// Joint ids of the chain from `root_body` (exclusive) to `tip_body` (inclusive). Empty when
// the path has no hinge or slide joint. Throws std::invalid_argument when `tip_body` is not
// below `root_body`.
std::vector<int> chainJoints(const mjModel* m, int root_body, int tip_body);

// Hinge and slide joints of the model not in `chain` and not in `excluded` (for messages).
std::vector<int> jointsOffChain(const mjModel* m, const std::vector<int>& chain, const std::vector<int>& excluded);

// "name" of a joint / body / actuator, or "joint<id>" / "body<id>" / "actuator<id>" when it has none.
std::string jointName(const mjModel* m, int j);
std::string bodyName(const mjModel* m, int b);
std::string actuatorName(const mjModel* m, int a);

// Comma-separated names of the joints.
std::string jointList(const mjModel* m, const std::vector<int>& joints);

}  // namespace vmsim
