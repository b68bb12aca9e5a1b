// Builds the resolved-rate controller of a config for a loaded plant: the one place that
// turns the controller.* keys into RateControllerSettings (used by runs, bench and check).
// Per-DOF lists (controller.weights, controller.speed_limit) are over zeta = [nu; q_arm_dot];
// with vehicle.lock the vehicle's entries of a full-length list are dropped, so a config
// written for the free vehicle also runs locked.
#pragma once

#include "core/config.h"
#include "core/rate_controller.h"
#include "sim/plant.h"

namespace vmsim {

RateControllerSettings controllerSettings(const Config& c, const Plant& plant);

// Throws ConfigError naming the config file, the key and the zeta DOF names on a size mismatch.
RateController makeRateController(const Config& c, const Plant& plant);

}  // namespace vmsim
