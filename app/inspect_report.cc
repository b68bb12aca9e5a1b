#include "app/inspect_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

#include <Eigen/SVD>

#include "core/kinematics/rotation.h"
#include "sim/plant.h"

namespace vmsim::app {
namespace {

MeasuredJacobian measure(const Eigen::MatrixXd& J) {
  MeasuredJacobian m;
  m.singular_values = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  m.measures = measureJacobian(m.singular_values);
  return m;
}

// singular_values, manipulability, sigma_min, condition (null when infinite).
nlohmann::json measuresJson(const MeasuredJacobian& m) {
  const Eigen::VectorXd& sv = m.singular_values;
  const double cond = m.measures.condition;
  return {{"singular_values", std::vector<double>(sv.data(), sv.data() + sv.size())},
          {"manipulability", m.measures.manipulability},
          {"sigma_min", m.measures.sigma_min},
          {"condition", std::isfinite(cond) ? nlohmann::json(cond) : nlohmann::json(nullptr)}};
}

// Sets the plant's arm to `q` (empty: leaves model.q0); throws std::invalid_argument on a size mismatch.
void setArm(Plant* plant, const std::vector<double>& q) {
  if (q.empty()) return;
  if (static_cast<int>(q.size()) != plant->armDof()) {
    throw std::invalid_argument("--q has " + std::to_string(q.size()) + " values; the model has " +
                                std::to_string(plant->armDof()) + " arm joints");
  }
  plant->setArmPositions(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
}

// The vehicle line and its pose eta.
void printVehicle(std::ostream& out, const InspectedVehicle& v) {
  out << "vehicle  " << v.type << " base '" << v.body << "'" << (v.locked ? " (locked: not in zeta)" : "")
      << ", nu = [";
  for (size_t i = 0; i < v.nu.size(); ++i) out << (i ? " " : "") << v.nu[i];
  out << "]\neta      x y z = [" << v.eta.head<3>().transpose() << "] m, roll pitch yaw = ["
      << v.eta.tail<3>().transpose() << "] rad\n";
}

// J as a table: a header of the DOF names, one line per twist row, columns at least 10 wide.
void printJacobian(std::ostream& out, const Inspection& in) {
  out << "Jacobian 6 x " << in.J.cols() << " over zeta (rows vx vy vz [m/s] wx wy wz [rad/s], world frame; "
      << "one column per DOF of zeta)\n";
  const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  size_t width = 10;
  for (const auto& n : in.dofs) width = std::max(width, n.size() + 1);
  out << "     ";
  for (const auto& n : in.dofs) out << std::setw(static_cast<int>(width)) << n;
  out << "\n";
  for (int r = 0; r < 6; ++r) {
    out << "  " << names[r] << " ";
    for (Eigen::Index k = 0; k < in.J.cols(); ++k) out << std::setw(static_cast<int>(width)) << in.J(r, k);
    out << "\n";
  }
}

// The measures of the full J, then of the task rows (conditions to 3 significant digits).
void printMeasures(std::ostream& out, const Inspection& in) {
  const JacobianMeasures& jm = in.full.measures;
  out << "singular values [" << in.full.singular_values.transpose() << "]\n";
  out << "manipulability " << jm.manipulability << "   sigma_min " << jm.sigma_min << "   condition "
      << std::defaultfloat << std::setprecision(3) << jm.condition << std::fixed << std::setprecision(5) << "\n";
  const MeasuredJacobian& task = in.task_measured;
  out << "task     " << toString(in.task) << " (" << in.task_rows << " x " << in.task_cols
      << ", what the controller solves and log.csv reports): singular values [" << task.singular_values.transpose()
      << "]\n         manipulability " << task.measures.manipulability << "   sigma_min " << task.measures.sigma_min
      << "   condition " << std::defaultfloat << std::setprecision(3) << task.measures.condition << "\n";
}

}  // namespace

Inspection inspectConfig(const Config& c, const std::vector<double>& q) {
  Plant plant(c);
  setArm(&plant, q);
  plant.refreshKinematics();
  Inspection in;
  plant.jacobian(&in.J);
  in.ee = plant.endEffector();
  in.full = measure(in.J);
  // The measures the controller sees (and the run logs): of the task rows of J.
  Eigen::MatrixXd J_task;
  taskJacobian(c.task, in.J, &J_task);
  in.task = c.task;
  in.task_rows = J_task.rows();
  in.task_cols = J_task.cols();
  in.task_measured = measure(J_task);
  in.q = plant.armPositions();
  in.dofs = plant.dofNames();
  in.arm_joints = plant.armJointNames();
  in.ee_description = plant.endEffectorSpec().describe();
  if (const Vehicle* veh = plant.vehicle()) {
    in.vehicle = InspectedVehicle{toString(veh->type()), c.vehicle.body, plant.vehicleLocked(), veh->nuNames(),
                                  veh->pose(plant.data())};
  }
  return in;
}

nlohmann::json inspectionJson(const Inspection& in) {
  nlohmann::json j;
  j["dofs"] = in.dofs;
  j["arm_joints"] = in.arm_joints;
  if (const auto& v = in.vehicle) {
    j["vehicle"] = {{"type", v->type},
                    {"body", v->body},
                    {"locked", v->locked},
                    {"nu", v->nu},
                    {"eta", std::vector<double>(v->eta.data(), v->eta.data() + 6)}};
  }
  j["q"] = std::vector<double>(in.q.data(), in.q.data() + in.q.size());
  const Frame& ee = in.ee;
  j["ee_position"] = {ee.p.x(), ee.p.y(), ee.p.z()};
  j["ee_rotation"] = {
      {ee.R(0, 0), ee.R(0, 1), ee.R(0, 2)}, {ee.R(1, 0), ee.R(1, 1), ee.R(1, 2)}, {ee.R(2, 0), ee.R(2, 1), ee.R(2, 2)}};
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    std::vector<double> row(static_cast<size_t>(in.J.cols()));
    for (Eigen::Index k = 0; k < in.J.cols(); ++k) row[static_cast<size_t>(k)] = in.J(r, k);
    rows.push_back(row);
  }
  j["jacobian"] = rows;
  j["jacobian_rows"] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  j["jacobian_columns"] = in.dofs;
  j.update(measuresJson(in.full));  // of the full 6-row J, at the top level
  j["task"] = measuresJson(in.task_measured);
  j["task"]["space"] = toString(in.task);
  j["task"]["rows"] = in.task_rows;
  return j;
}

void printInspection(std::ostream& out, const Inspection& in, const std::string& config_path) {
  out << std::fixed << std::setprecision(5);
  out << "config   " << config_path << "\n";
  if (in.vehicle) printVehicle(out, *in.vehicle);
  out << "arm q    ";
  for (size_t i = 0; i < in.arm_joints.size(); ++i)
    out << in.arm_joints[i] << "=" << in.q[static_cast<Eigen::Index>(i)] << " ";
  out << "\nee pos   [" << in.ee.p.transpose() << "] m   (" << in.ee_description << ", world frame)\n";
  out << "ee rot   rotation vector [" << rotationVector(in.ee.R).transpose() << "] rad\n";
  printJacobian(out, in);
  printMeasures(out, in);
}

}  // namespace vmsim::app
