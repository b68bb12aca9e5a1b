#include "sim/controller_setup.h"

#include <stdexcept>
#include <string>

#include "sim/model/model_joint_ranges.h"

namespace vmsim {

namespace {

// A per-DOF list as given in the config; with a locked vehicle, a list sized for the free
// vehicle (nnu + arm) loses its first nnu entries.
Eigen::VectorXd perDofList(const double* v, Eigen::Index size, const Plant& plant) {
  Eigen::Index first = 0;
  if (plant.vehicleLocked() && size == plant.vehicle()->nnu() + plant.armDof()) first = plant.vehicle()->nnu();
  return Eigen::Map<const Eigen::VectorXd>(v + first, size - first);
}

}  // namespace

RateControllerSettings controllerSettings(const Config& c, const Plant& plant) {
  RateControllerSettings s;
  s.task = c.task;
  s.method = c.controller.method;
  s.solver = c.controller.solver;
  s.solver.weights = perDofList(c.controller.solver.weights.data(), c.controller.solver.weights.size(), plant);
  s.gain = Eigen::Map<const Eigen::VectorXd>(c.controller.gain.data(), static_cast<Eigen::Index>(c.controller.gain.size()));
  s.feedforward = c.controller.feedforward;
  s.open_loop = c.controller.open_loop;
  s.speed_limit = perDofList(c.controller.speed_limit.data(),
                             static_cast<Eigen::Index>(c.controller.speed_limit.size()), plant);
  s.tasks = c.tasks;
  s.priority = c.controller.priority;
  s.joint_limits = c.controller.joint_limits;
  s.model.nnu = plant.nnu();
  s.model.floating = plant.vehicle() && plant.vehicle()->type() == VehicleType::Floating && !plant.vehicleLocked();
  s.model.q0 = plant.armPositions();
  s.model.revolute = modelJointIsHinge(plant.model(), plant.armJointIds());
  s.ranges = plant.armRanges();
  // 'inverse' solves square Jacobians only: the default stack keeps the guarantee, not the task
  if (s.method == SolverMethod::Inverse && s.tasks.empty()) s.tasks = defaultTaskList(false);
  if (c.sim.mode == SimMode::Dynamic) {
    // the velocity loop lags: brake over 5 / kv more, and stay 1e-3 inside each range end
    s.braking_time = 5.0 / c.low_level.kv;
    s.range_band = 1e-3;
  }
  return s;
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

RateController makeRateController(const Config& c, const Plant& plant) {
  try {
    return RateController(controllerSettings(c, plant), plant.nzeta());
  } catch (const std::invalid_argument& ex) {
    std::string dofs;
    for (const std::string& n : plant.dofNames()) dofs += (dofs.empty() ? "" : ", ") + n;
    // The core messages start with the key ("controller.weights: ..."): name it with its line.
    std::string what = ex.what(), key = "controller.method";
    const size_t colon = what.find(": ");
    if (colon != std::string::npos && findSchemaEntry(what.substr(0, colon))) {
      key = what.substr(0, colon);
      what = what.substr(colon + 2);
    }
    throw ConfigError(c.describeKey(key) + ": " + what + " (zeta = [" + dofs + "])");
  }
}

}  // namespace vmsim
