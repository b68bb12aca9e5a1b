// The adapter from a config to the control core's typed parameters (core/control/
// rate_controller.h), for a loaded plant: the one place that turns controller.* and tasks into
// RateControllerSettings and checks what depends on the model, each message with the key's
// file and line (used by runs, bench and check). The core then only asserts.
//  - Per-DOF lists (controller.weights, controller.speed_limit) are over zeta = [nu; q_arm_dot];
//    with vehicle.lock the vehicle's entries of a full-length list are dropped, so a config
//    written for the free vehicle also runs locked. A scalar speed limit applies to every DOF.
//  - The stack: `tasks` as given (a posture without q gets the model's q0), or the default:
//    the ee task, with the joint_limits task (its default keys) above it when a controlled
//    joint is limited, controller.joint_limits is on and the method is not inverse (which
//    solves square Jacobians only).
//  - The range guarantee (controller.joint_limits): in dynamic mode its horizon adds
//    5 / low_level.kv for the velocity loop's lag, and it keeps the reference 1e-3 inside each
//    range end.
#pragma once

#include "core/config/config.h"
#include "core/control/rate_controller.h"
#include "sim/plant.h"

namespace vmsim {

// Throws ConfigError naming the config file, the key and the zeta DOF names where a value does
// not fit the plant.
RateControllerSettings controllerSettings(const Config& c, const Plant& plant);
RateController makeRateController(const Config& c, const Plant& plant);

// The controller's inputs at the plant's current state (kinematics up to date): J, the ee
// frame, the target, the arm positions (into q, reused) and the vehicle's orientation.
TaskInputs controllerInputs(const Plant& plant, const Matrix6Xd& J, const TargetState& target, Eigen::VectorXd* q);

}  // namespace vmsim
