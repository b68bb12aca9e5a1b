// Builds the resolved-rate controller of a config for a loaded plant: the one place that
// turns the controller.* keys into RateControllerSettings (used by runs, bench and check).
// Per-DOF lists (controller.weights, controller.speed_limit) are over zeta = [nu; q_arm_dot];
// with vehicle.lock the vehicle's entries of a full-length list are dropped, so a config
// written for the free vehicle also runs locked.
#pragma once

#include "core/config/config.h"
#include "core/control/rate_controller.h"
#include "sim/plant.h"

namespace vmsim {

// The task stack (tasks, controller.priority), the arm's ranges from the model and the
// range guarantee (controller.joint_limits; in dynamic mode its horizon adds 5 / low_level.kv for
// the velocity loop's lag, and it keeps the reference 1e-3 inside each range end) come from the config and the plant.
RateControllerSettings controllerSettings(const Config& c, const Plant& plant);

// Throws ConfigError naming the config file, the key and the zeta DOF names on a size mismatch.
RateController makeRateController(const Config& c, const Plant& plant);

// The controller's inputs at the plant's current state (kinematics up to date): J, the ee
// frame, the target, the arm positions (into q, reused) and the vehicle's orientation.
TaskInputs controllerInputs(const Plant& plant, const Matrix6Xd& J, const TargetState& target, Eigen::VectorXd* q);

}  // namespace vmsim
