// How dynamic mode drives the controlled joints (low_level.drive), decided once from the
// model's actuators (actuator_inventory.h):
//   auto:      the model's actuators when every controlled joint has exactly one joint
//              actuator of a kind vmsim can command (position-like, velocity, motor);
//              otherwise the torque loop.
//   actuators: the model's actuators; a ConfigError (exit 2) names the joint that has none,
//              two, or one of another kind.
//   torque:    vmsim's joint velocity loop writes joint torques (qfrc_applied); actuators
//              on the controlled joints are disabled (their force set to zero), never left
//              to fight it.
// Actuators that neither drive a controlled joint nor belong to the vehicle (a gripper) keep
// their initial (keyframe) ctrl. Every disabled or held actuator is named in a warning.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/config/config.h"
#include "sim/model/actuator_inventory.h"

namespace vmsim {

struct DrivePlan {
  LowLevelDrive requested = LowLevelDrive::Auto;
  bool use_actuators = false;            // false: the torque loop
  std::vector<int> joint_actuator;       // per controlled joint: the actuator (use_actuators), else -1
  std::vector<ActuatorKind> joint_kind;  // per controlled joint (use_actuators)
  std::vector<int> disabled;             // actuators on controlled joints switched off (torque loop)
  std::vector<int> held;                 // other non-vehicle actuators held at their initial ctrl
  std::string why_torque;                // auto -> torque: the first joint that prevented the actuators
  std::vector<std::string> warnings;
  const char* used() const { return use_actuators ? "actuators" : "torque"; }
};

// `joints`: the controlled joint ids in zeta order; `vehicle_actuators`: driven by the
// vehicle's own controller (thrusters, wheels), left out. Throws ConfigError prefixed `where`, the
// place of the key ("c.yaml:7:9: key 'low_level.drive'").
DrivePlan planDrive(const mjModel* m, const std::vector<int>& joints, const std::vector<int>& vehicle_actuators,
                    LowLevelDrive requested, const std::string& where);

// Sets the disabled actuators' gain and bias to zero (they produce no force).
void disableActuators(mjModel* m, const std::vector<int>& actuators);

}  // namespace vmsim
