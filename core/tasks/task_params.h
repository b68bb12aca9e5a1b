// One task of the stack as the control core takes it: fully specified by the caller (the
// config layer fills every default from its task table, core/config/task_config.h, and checks
// every value against the model before the core sees it; the core asserts).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/choices.h"

namespace vmsim {

struct TaskParams {
  TaskType type = TaskType::Ee;
  // Gain K [1/s]: 1 entry (scalar) or one per task row, each > 0. Unused by the ee task, whose
  // gain is the controller's (RateControllerSettings::gain).
  Eigen::VectorXd gain;
  double margin = 0;                              // joint_limits: zone width [rad | m], > 0
  std::vector<int> axes;                          // vehicle_attitude: distinct indices into (roll, pitch, yaw)
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // vehicle_attitude: desired angles [rad]
  double yaw = 0;                                 // vehicle_heading: desired heading [rad]
  Eigen::VectorXd q;                              // posture: desired arm positions, n_arm [rad | m]
};

}  // namespace vmsim
