// The `tasks:` list of a config (docs/task_priority.md): the stack in priority order, highest
// first, each element {type: <task type>, <its keys>}. Absent = [{type: ee}] (plus the
// joint_limits task when the model has limited joints and controller.joint_limits is on).
//   joint_limits {margin: m|rad > 0 = 0.1, gain: 2}   set-based, within margin of a range end
//   ee {}                                             task.space + target + controller.gain
//   vehicle_attitude {axes: [roll, pitch], rpy: [0, 0, 0] rad, gain: 1}   floating base
//   vehicle_heading {yaw: 0 rad, gain: 1}             floating or wheeled base
//   posture {q: [...] (default model q0), gain: 0.5}  arm joints toward q
//   manipulability {gain: 0.2}                        ascend sqrt(det J J^T) of the ee task
// gain: a scalar or one value per task row, > 0 [1/s].
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "core/choices.h"
#include "core/config/config_schema.h"

namespace vmsim {


struct TaskSpec {
  TaskType type = TaskType::Ee;
  std::vector<double> gain;          // empty = the type's default (ee: controller.gain)
  double margin = 0.1;               // joint_limits [rad | m]
  std::vector<int> axes{0, 1};       // vehicle_attitude: indices into (roll, pitch, yaw)
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // vehicle_attitude [rad]
  double yaw = 0;                    // vehicle_heading [rad]
  std::vector<double> q;             // posture [rad | m]; empty = q0
  std::string where;                 // "file:line: tasks[i]" for messages about this task
  std::string gain_where, q_where;   // where its gain / q was given
};

// Validates and parses the `tasks` node (a non-empty list). Throws ConfigError naming
// file:line, the key (tasks[i].key), the value and what is allowed.
std::vector<TaskSpec> parseTaskList(const YAML::Node& tasks, const ValueOrigins& origins);

// The default stack: [{type: ee}], with joint_limits on top when `joint_limits` is set.
std::vector<TaskSpec> defaultTaskList(bool joint_limits);

}  // namespace vmsim
