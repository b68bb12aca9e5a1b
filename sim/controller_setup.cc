#include "sim/controller_setup.h"

#include <string>

#include "sim/distance_sensors.h"
#include "sim/model/model_joint_ranges.h"

namespace vmsim {

namespace {

std::string zetaNames(const Plant& plant) {
  std::string dofs;
  for (const std::string& n : plant.dofNames()) dofs += (dofs.empty() ? "" : ", ") + n;
  return " (zeta = [" + dofs + "])";
}

// A per-DOF list as given in the config; with a locked vehicle, a list sized for the free
// vehicle (nnu + arm) loses its first nnu entries.
Eigen::VectorXd perDofList(const double* v, Eigen::Index size, const Plant& plant) {
  Eigen::Index first = 0;
  if (plant.vehicleLocked() && size == plant.vehicle()->nnu() + plant.armDof()) first = plant.vehicle()->nnu();
  return Eigen::Map<const Eigen::VectorXd>(v + first, size - first);
}

Eigen::VectorXd speedLimits(const Config& c, const Plant& plant) {
  const std::vector<double>& given = c.controller.speed_limit;
  const Eigen::VectorXd v = perDofList(given.data(), static_cast<Eigen::Index>(given.size()), plant);
  const int n = plant.nzeta();
  if (v.size() == 1) return Eigen::VectorXd::Constant(n, v[0]);
  if (v.size() != n) {
    throw ConfigError(c.describeKey("controller.speed_limit") + ": " + std::to_string(v.size()) +
                      " values given, expected 1 or " + std::to_string(n) + zetaNames(plant));
  }
  return v;
}

Eigen::VectorXd weights(const Config& c, const Plant& plant) {
  const Eigen::VectorXd& given = c.controller.solver.weights;
  const Eigen::VectorXd w = perDofList(given.data(), given.size(), plant);
  if (c.controller.method == SolverMethod::Wdls && w.size() != 0 && w.size() != plant.nzeta()) {
    throw ConfigError(c.describeKey("controller.weights") + ": " + std::to_string(w.size()) + " weights given for " +
                      std::to_string(plant.nzeta()) + " DOFs" + zetaNames(plant));
  }
  return c.controller.method == SolverMethod::Wdls ? w : Eigen::VectorXd();
}

// A task of the config checked against the model, posture's q filled with q0.
TaskParams taskFor(const TaskConfig& t, const Plant& plant, const JointRanges& ranges, int sensor,
                   const DistanceSensors& sensors) {
  TaskParams p = t.params;
  if (sensor >= 0) {  // vehicle_altitude, obstacle: their readings' index and rows
    p.sensor = sensor;
    p.rows = sensors.rows(sensor);
  }
  if (p.type == TaskType::JointLimits && !ranges.anyLimited()) {
    throw ConfigError(t.where +
                      ": a joint_limits task needs limited joints; none of the controlled joints has a range "
                      "(MJCF: limited=\"true\" range=\"lo hi\", or autolimits; DH: range: [lo, hi])");
  }
  if (p.type == TaskType::Posture) {
    if (p.q.size() == 0) p.q = plant.armPositions();
    if (p.q.size() != plant.armDof()) {
      throw ConfigError(t.q_where + ": " + std::to_string(p.q.size()) + " values given for " +
                        std::to_string(plant.armDof()) + " controlled arm joints");
    }
  }
  const int rows = p.type == TaskType::JointLimits || p.type == TaskType::Posture || p.type == TaskType::Manipulability
                       ? plant.armDof()
                   : p.type == TaskType::VehicleAttitude ? static_cast<int>(p.axes.size())
                                                         : p.rows;
  if (p.type != TaskType::Ee && p.gain.size() != 1 && p.gain.size() != rows) {
    throw ConfigError((t.gain_where.empty() ? t.where : t.gain_where) + ": " + std::to_string(p.gain.size()) +
                      " gains given, expected 1 or " + std::to_string(rows));
  }
  return p;
}

std::vector<TaskParams> taskStack(const Config& c, const Plant& plant, const JointRanges& ranges) {
  std::vector<TaskParams> out;
  const DistanceSensors sensors(c, plant);  // validates the geoms and bodies of obstacle tasks
  for (size_t i = 0; i < c.tasks.size(); ++i) {
    out.push_back(taskFor(c.tasks[i], plant, ranges, sensors.sensorOf(i), sensors));
  }
  if (!out.empty()) return out;
  // the default stack
  if (c.controller.joint_limits && ranges.anyLimited() && c.controller.method != SolverMethod::Inverse) {
    out.push_back(defaultTaskParams(TaskType::JointLimits));
  }
  out.push_back(defaultTaskParams(TaskType::Ee));
  return out;
}

}  // namespace

RateControllerSettings controllerSettings(const Config& c, const Plant& plant) {
  RateControllerSettings s;
  s.task = c.task;
  s.method = c.controller.method;
  s.solver = c.controller.solver;
  s.solver.weights = weights(c, plant);
  s.gain =
      Eigen::Map<const Eigen::VectorXd>(c.controller.gain.data(), static_cast<Eigen::Index>(c.controller.gain.size()));
  s.feedforward = c.controller.feedforward;
  s.open_loop = c.controller.open_loop;
  s.speed_limit = speedLimits(c, plant);
  s.priority = c.controller.priority;
  s.model.nnu = plant.nnu();
  s.model.floating = plant.vehicle() && !plant.vehicleLocked() && plant.vehicle()->turnsFreely();
  s.model.q0 = plant.armPositions();
  s.model.revolute = modelJointIsHinge(plant.model(), plant.armJointIds());
  s.ranges = plant.armRanges();
  s.tasks = taskStack(c, plant, s.ranges);
  s.range_guarantee = c.controller.joint_limits;
  if (c.sim.mode == SimMode::Dynamic) {
    // the velocity loop lags: brake over 5 / kv more, and stay 1e-3 inside each range end
    s.braking_time = 5.0 / c.low_level.kv;
    s.range_band = 1e-3;
  }
  return s;
}

RateController makeRateController(const Config& c, const Plant& plant) {
  return RateController(controllerSettings(c, plant), plant.nzeta());
}

TaskInputs controllerInputs(const Plant& plant, const Matrix6Xd& J, const TargetState& target, Eigen::VectorXd* q) {
  TaskInputs in;
  in.ee_jacobian = &J;
  in.ee = plant.endEffector();
  in.target = target;
  // q straight from qpos into the caller's vector (plant.armPositions() would allocate a new one)
  const std::vector<int>& adr = plant.armQposAddresses();
  q->resize(static_cast<Eigen::Index>(adr.size()));
  for (size_t i = 0; i < adr.size(); ++i) (*q)[static_cast<Eigen::Index>(i)] = plant.data()->qpos[adr[i]];
  in.q_arm = q;
  if (plant.vehicle()) in.vehicle_R = plant.vehicle()->rotation(plant.data());
  return in;
}

}  // namespace vmsim
