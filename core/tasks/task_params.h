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
  // Set-based tasks (core/tasks/inequality_task.h): the bound (vehicle_altitude's min,
  // obstacle's min_distance) [m], the margin above it [rad | m] (> 0), how rows enter the stack.
  double bound = 0;
  double margin = 0;
  ActivationMode activation = ActivationMode::Smooth;
  // Tasks whose distances the simulator measures (vehicle_altitude, obstacle): the index of
  // their readings in TaskInputs::sensed, and the number of rows (obstacle: one per robot body).
  int sensor = -1;
  int rows = 1;
  std::vector<int> axes;                          // vehicle_attitude: distinct indices into (roll, pitch, yaw)
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // vehicle_attitude: desired angles [rad]
  double yaw = 0;                                 // vehicle_heading: desired heading [rad]
  Eigen::VectorXd q;                              // posture: desired arm positions, n_arm [rad | m]
};

}  // namespace vmsim
