// What `vmsim inspect CONFIG` shows of an experiment: the plant at one arm configuration (its
// DOFs, vehicle pose, end-effector pose), the 6 x n Jacobian over zeta = [nu; q_arm_dot] and
// the measures of its singular values, of all 6 rows and of the task's rows; as text or JSON.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/config/config.h"
#include "core/kinematics/geometric_jacobian.h"
#include "core/kinematics/task_space.h"
#include "core/kinematics/vehicle_pose.h"
#include "core/solvers/jacobian_measures.h"

namespace vmsim::app {

// A Jacobian's singular values (descending) and the measures from them (manipulability,
// sigma_min, condition).
struct MeasuredJacobian {
  Eigen::VectorXd singular_values;
  JacobianMeasures measures;
};

struct InspectedVehicle {
  std::string type;                 // toString(VehicleType)
  std::string body;                 // vehicle.body, the body with the free joint
  bool locked = false;              // locked: its nu are not in zeta
  std::vector<std::string> nu;      // its velocity DOFs' names
  Vector6d eta = Vector6d::Zero();  // pose: x y z [m], roll pitch yaw [rad], world frame
};

struct Inspection {
  std::vector<std::string> dofs;  // zeta's DOFs [nu; arm joints]: the Jacobian's columns
  std::vector<std::string> arm_joints;
  Eigen::VectorXd q;                        // arm joint positions [rad or m], one per arm joint
  std::optional<InspectedVehicle> vehicle;  // none for a fixed base
  Frame ee;                                 // end-effector pose, world frame
  std::string ee_description;               // "site 'ee'", "body 'tool0' + [0 0 0.1] m"
  Matrix6Xd J;                              // 6 x n: rows vx vy vz [m/s] wx wy wz [rad/s], world frame
  MeasuredJacobian full;                    // of all 6 rows of J
  TaskSpace task = TaskSpace::Position;
  Eigen::Index task_rows = 0, task_cols = 0;  // the task Jacobian's size (task rows of J)
  MeasuredJacobian task_measured;             // of the task rows: what the controller sees (and log.csv)
};

// The config's plant at arm configuration `q` (one value per arm joint; empty: model.q0).
// Throws std::invalid_argument when q has another size.
Inspection inspectConfig(const Config& config, const std::vector<double>& q);

// The JSON form: the measures of the full J at the top level, the task's under "task".
nlohmann::json inspectionJson(const Inspection& inspection);

// The text form (5 decimals), its first line naming `config_path`.
void printInspection(std::ostream& out, const Inspection& inspection, const std::string& config_path);

}  // namespace vmsim::app
