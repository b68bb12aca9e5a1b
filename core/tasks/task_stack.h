// Builds the tasks of a stack from their specs (core/config/task_config.h) for one model: the one
// factory of the task types. Names are unique: the type's name, then "<type>_2", ...
#pragma once

#include <memory>
#include <vector>

#include "core/control/joint_ranges.h"
#include "core/config/task_config.h"
#include "core/tasks/ee_task.h"
#include "core/tasks/task.h"

namespace vmsim {

struct TaskStack {
  std::vector<std::unique_ptr<Task>> owned;
  std::vector<Task*> tasks;  // priority order
  EeTask* ee = nullptr;      // the stack's ee task
  int ee_level = 0;          // its index in `tasks`
};

// Throws ConfigError naming the spec's `where` when a task does not fit the model (a vehicle
// task without a vehicle, a posture of the wrong length, joint_limits without limited joints).
TaskStack makeTaskStack(const std::vector<TaskSpec>& specs, const TaskModel& model, const JointRanges& ranges,
                        const EeTaskSettings& ee);

}  // namespace vmsim
