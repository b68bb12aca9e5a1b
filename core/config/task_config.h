// The `tasks:` list of a config (docs/task_priority.md): the stack in priority order, highest
// first, each element {type: <task type>, <its keys>}. Every key of every task type, with its
// default, unit and meaning, is in one table (taskTypeTable); the parser fills each task's
// parameters from it, so the control core receives them complete (core/tasks/task_params.h).
// Absent = the default stack, decided where the model is known (sim/controller_setup.h).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/choices.h"
#include "core/config/config_schema.h"
#include "core/tasks/task_params.h"

namespace vmsim {

// A task of the config: its parameters (defaults filled) and where the user gave them.
struct TaskConfig {
  TaskParams params;                       // posture's q empty: the model's q0 (filled with the model)
  std::vector<std::string> geoms, bodies;  // obstacle: its geoms, the robot bodies kept clear (empty: all)
  std::string where;                       // "file:line:col: key 'tasks[i]'" (or the default stack's name)
  std::string gain_where, q_where;         // where its gain / q was given ("" = the default)
};

// A key of a task type: name, default (YAML text; "" = none), unit, meaning.
struct TaskKey {
  const char* name;
  const char* default_yaml;
  const char* unit;
  const char* meaning;
  bool required = false;  // the task needs it (no default)
};
struct TaskTypeInfo {
  TaskType type;
  std::vector<TaskKey> keys;  // besides `type`
  const char* meaning;
};
// Every task type in the order of core/choices.h.
const std::vector<TaskTypeInfo>& taskTypeTable();
const TaskTypeInfo& taskTypeInfo(TaskType type);

// The parameters of a task of `type` with every key at its default.
TaskParams defaultTaskParams(TaskType type);

// Validates and parses the `tasks` node (a non-empty list with exactly one ee task). Throws
// ConfigError naming file:line, the key (tasks[i].key), the value and what is allowed.
std::vector<TaskConfig> parseTaskList(const YAML::Node& tasks, const ValueOrigins& origins);

// The schema's description of `tasks`, generated from taskTypeTable.
const std::string& taskListDescription();

}  // namespace vmsim
