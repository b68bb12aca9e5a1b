#include "core/tasks/task_stack.h"

#include <map>
#include <string>

#include "core/expects.h"
#include "core/tasks/joint_limits_task.h"
#include "core/tasks/manipulability_task.h"
#include "core/tasks/posture_task.h"
#include "core/tasks/sensed_distance_task.h"
#include "core/tasks/vehicle_attitude_task.h"
#include "core/tasks/vehicle_heading_task.h"

namespace vmsim {

namespace {

std::unique_ptr<Task> makeTask(const TaskParams& p, const TaskModel& model, const JointRanges& ranges,
                               const EeTaskSettings& ee) {
  switch (p.type) {
    case TaskType::Ee: return std::make_unique<EeTask>(ee, model.nzeta);
    case TaskType::JointLimits: return std::make_unique<JointLimitsTask>(model, ranges, p.margin, p.gain, p.activation);
    case TaskType::VehicleAttitude: return std::make_unique<VehicleAttitudeTask>(model, p.axes, p.rpy, p.gain);
    case TaskType::VehicleHeading: return std::make_unique<VehicleHeadingTask>(model, p.yaw, p.gain);
    case TaskType::Posture: return std::make_unique<PostureTask>(model, p.q, p.gain);
    case TaskType::Manipulability: return std::make_unique<ManipulabilityTask>(model, ee.space, p.gain);
    case TaskType::VehicleAltitude:
      VMSIM_EXPECTS(model.floating && model.nnu == 6, "vehicle_altitude: a floating vehicle that moves");
      return std::make_unique<SensedDistanceTask>("vehicle_altitude", 1, p.sensor, p.bound, p.margin, model, p.gain,
                                                  p.activation);
    case TaskType::Obstacle:
      return std::make_unique<SensedDistanceTask>("obstacle", p.rows, p.sensor, p.bound, p.margin, model, p.gain,
                                                  p.activation);
  }
  VMSIM_EXPECTS(false, "a task type of the name table");
}

}  // namespace

TaskStack makeTaskStack(const std::vector<TaskParams>& tasks, const TaskModel& model, const JointRanges& ranges,
                        const EeTaskSettings& ee) {
  TaskStack stack;
  std::map<std::string, int> seen;
  for (const TaskParams& p : tasks) {
    std::unique_ptr<Task> t = makeTask(p, model, ranges, ee);
    const int n = ++seen[t->name()];
    if (n > 1) t->setName(t->name() + "_" + std::to_string(n));
    if (p.type == TaskType::Ee) {
      VMSIM_EXPECTS(stack.ee == nullptr, "one ee task in a stack");
      stack.ee = static_cast<EeTask*>(t.get());
      stack.ee_level = static_cast<int>(stack.tasks.size());
    }
    stack.tasks.push_back(t.get());
    stack.owned.push_back(std::move(t));
  }
  VMSIM_EXPECTS(stack.ee != nullptr, "one ee task in a stack");
  return stack;
}

}  // namespace vmsim
