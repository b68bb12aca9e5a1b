#include "core/tasks/task_stack.h"

#include <map>
#include <stdexcept>

#include "core/config/config_schema.h"
#include "core/tasks/joint_limits_task.h"
#include "core/tasks/manipulability_task.h"
#include "core/tasks/posture_task.h"
#include "core/tasks/vehicle_attitude_task.h"
#include "core/tasks/vehicle_heading_task.h"

namespace vmsim {

namespace {

Eigen::VectorXd gainOr(const TaskSpec& s, double fallback) {
  if (s.gain.empty()) return Eigen::VectorXd::Constant(1, fallback);
  return Eigen::Map<const Eigen::VectorXd>(s.gain.data(), static_cast<Eigen::Index>(s.gain.size()));
}

std::unique_ptr<Task> makeTask(const TaskSpec& s, const TaskModel& model, const JointRanges& ranges,
                               const EeTaskSettings& ee) {
  switch (s.type) {
    case TaskType::Ee: return std::make_unique<EeTask>(ee, model.nzeta);
    case TaskType::JointLimits:
      if (!ranges.anyLimited()) {
        throw ConfigError(s.where + ": a joint_limits task needs limited joints; none of the controlled joints has a range "
                          "(MJCF: limited=\"true\" range=\"lo hi\", or autolimits; DH: range: [lo, hi])");
      }
      return std::make_unique<JointLimitsTask>(model, ranges, s.margin, gainOr(s, 2.0));
    case TaskType::VehicleAttitude:
      if (!model.floating || model.nnu != 6) {
        throw ConfigError(s.where + ": a vehicle_attitude task needs a floating vehicle that moves (vehicle.type floating, vehicle.lock false)");
      }
      return std::make_unique<VehicleAttitudeTask>(model, s.axes, s.rpy, gainOr(s, 1.0));
    case TaskType::VehicleHeading:
      if (model.nnu == 0) {
        throw ConfigError(s.where + ": a vehicle_heading task needs a vehicle that moves (vehicle.type floating or wheeled, vehicle.lock false)");
      }
      return std::make_unique<VehicleHeadingTask>(model, s.yaw, gainOr(s, 1.0));
    case TaskType::Posture: {
      if (!s.q.empty() && static_cast<int>(s.q.size()) != model.narm()) {
        throw ConfigError(s.q_where + ": " + std::to_string(s.q.size()) + " values given for " + std::to_string(model.narm()) +
                          " controlled arm joints");
      }
      const Eigen::VectorXd q = s.q.empty() ? model.q0 : Eigen::Map<const Eigen::VectorXd>(s.q.data(), static_cast<Eigen::Index>(s.q.size()));
      return std::make_unique<PostureTask>(model, q, gainOr(s, 0.5));
    }
    case TaskType::Manipulability: return std::make_unique<ManipulabilityTask>(model, ee.space, gainOr(s, 0.2));
  }
  throw std::logic_error("unknown task type");
}

}  // namespace

TaskStack makeTaskStack(const std::vector<TaskSpec>& specs, const TaskModel& model, const JointRanges& ranges,
                        const EeTaskSettings& ee) {
  TaskStack stack;
  std::map<std::string, int> seen;
  for (const TaskSpec& s : specs) {
    std::unique_ptr<Task> t;
    try {
      t = makeTask(s, model, ranges, ee);
    } catch (const std::invalid_argument& ex) {  // gain sizes and the like
      // The ee task's gain is controller.gain ("controller.gain: ..."): the caller names that
      // key with its line (makeRateController, sim/controller_setup.cc).
      if (s.type == TaskType::Ee) throw;
      throw ConfigError((s.gain_where.empty() ? s.where : s.gain_where) + ": " + ex.what());
    }
    const int n = ++seen[t->name()];
    if (n > 1) t->setName(t->name() + "_" + std::to_string(n));
    if (s.type == TaskType::Ee) {
      stack.ee = static_cast<EeTask*>(t.get());
      stack.ee_level = static_cast<int>(stack.tasks.size());
    }
    stack.tasks.push_back(t.get());
    stack.owned.push_back(std::move(t));
  }
  if (!stack.ee) throw ConfigError("the task stack has no ee task");
  return stack;
}

}  // namespace vmsim
