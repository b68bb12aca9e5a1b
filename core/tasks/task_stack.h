// Builds the tasks of a stack from their parameters (core/tasks/task_params.h) for one model:
// the one factory of the task types. Names are unique: the type's name, then "<type>_2", ...
// Preconditions (checked by the config layer with the user's file and line; asserted here):
// exactly one ee task; joint_limits only with a limited joint; vehicle_attitude only on a
// floating vehicle that moves, vehicle_heading on any vehicle that moves; a posture's q has
// n_arm entries.
#pragma once

#include <memory>
#include <vector>

#include "core/control/joint_ranges.h"
#include "core/tasks/ee_task.h"
#include "core/tasks/task.h"
#include "core/tasks/task_params.h"

namespace vmsim {

struct TaskStack {
  std::vector<std::unique_ptr<Task>> owned;
  std::vector<Task*> tasks;  // priority order
  EeTask* ee = nullptr;      // the stack's ee task
  int ee_level = 0;          // its index in `tasks`
};

TaskStack makeTaskStack(const std::vector<TaskParams>& tasks, const TaskModel& model, const JointRanges& ranges,
                        const EeTaskSettings& ee);

}  // namespace vmsim
