#include <algorithm>
#include <cctype>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/config/config.h"
#include "core/solvers/jacobian_measures.h"
#include "core/kinematics/rotation.h"
#include "core/kinematics/task_space.h"
#include "sim/model/model_report.h"
#include "sim/plant.h"

namespace vmsim::app {
namespace {

// A Jacobian's singular values and the measures from them (manipulability, sigma_min, condition).
struct Measured {
  Eigen::VectorXd singular_values;
  JacobianMeasures measures;
};

Measured measure(const Eigen::MatrixXd& J) {
  Measured m;
  m.singular_values = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  m.measures = measureJacobian(m.singular_values);
  return m;
}

nlohmann::json measuresJson(const Measured& m) {
  const Eigen::VectorXd& sv = m.singular_values;
  const double cond = m.measures.condition;
  return {{"singular_values", std::vector<double>(sv.data(), sv.data() + sv.size())},
          {"manipulability", m.measures.manipulability},
          {"sigma_min", m.measures.sigma_min},
          {"condition", std::isfinite(cond) ? nlohmann::json(cond) : nlohmann::json(nullptr)}};
}

// MODEL.xml / MODEL.urdf (any case) is a model file; anything else an experiment config.
bool isModelFile(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext == ".xml" || ext == ".urdf" || ext == ".mjcf";
}

}  // namespace

CommandRunner addInspectCommand(CLI::App& app) {
  struct Args {
    std::string config;
    std::vector<std::string> sets;
    std::vector<double> q;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("inspect", "Show DOFs, vehicle pose, end-effector pose, the 6 x n Jacobian over zeta = [nu; q_arm_dot] "
                                                "(world frame, linear rows first, named columns), singular values and manipulability; "
                                                "or, given a model file (.xml MJCF, .urdf), what vmsim reads from it");
  cmd->add_option("config", a->config, "Experiment config (YAML), or a model file MODEL.xml | MODEL.urdf (no config needed)")
      ->required()->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key (as for run)");
  cmd->add_option("--q", a->q, "Arm configuration, comma-separated (one value per arm joint; default: model.q0). "
                              "The vehicle pose is set with --set vehicle.eta0=[x,y,z,roll,pitch,yaw]")->delimiter(',');
  cmd->add_flag("--json", a->json, "Print JSON instead of text");
  return [a] {
    return guarded("inspect", [a] {
      if (isModelFile(a->config)) {
        if (!a->sets.empty() || !a->q.empty()) throw std::invalid_argument("--set and --q need an experiment config, not a model file");
        const nlohmann::ordered_json report = modelReport(loadModelFile(a->config), a->config);
        std::cout << (a->json ? report.dump(2) + "\n" : modelReportText(report));
        return kExitOk;
      }
      const Config c = loadConfigFile(a->config, a->sets);
      Plant plant(c);
      if (!a->q.empty()) {
        if (static_cast<int>(a->q.size()) != plant.armDof()) {
          throw std::invalid_argument("--q has " + std::to_string(a->q.size()) + " values; the model has " +
                                      std::to_string(plant.armDof()) + " arm joints");
        }
        plant.setArmPositions(Eigen::Map<const Eigen::VectorXd>(a->q.data(), static_cast<Eigen::Index>(a->q.size())));
      }
      plant.refreshKinematics();
      Matrix6Xd J;
      plant.jacobian(&J);
      const Frame ee = plant.endEffector();
      const Measured full = measure(J);
      const Eigen::VectorXd& sv = full.singular_values;
      const JacobianMeasures& jm = full.measures;
      // The measures the controller sees (and the run logs): of the task rows of J.
      Eigen::MatrixXd J_task;
      taskJacobian(c.task, J, &J_task);
      const Measured task = measure(J_task);
      const Eigen::Vector3d rv = rotationVector(ee.R);
      const Eigen::VectorXd q = plant.armPositions();
      const Vehicle* veh = plant.vehicle();
      const Vector6d eta = veh ? veh->pose(plant.data()) : Vector6d::Zero();
      if (a->json) {
        nlohmann::json j;
        j["dofs"] = plant.dofNames();
        j["arm_joints"] = plant.armJointNames();
        if (veh) {
          j["vehicle"] = {{"type", toString(veh->type())}, {"body", c.vehicle.body}, {"locked", plant.vehicleLocked()},
                          {"nu", veh->nuNames()},
                          {"eta", std::vector<double>(eta.data(), eta.data() + 6)}};
        }
        j["q"] = std::vector<double>(q.data(), q.data() + q.size());
        j["ee_position"] = {ee.p.x(), ee.p.y(), ee.p.z()};
        j["ee_rotation"] = {{ee.R(0, 0), ee.R(0, 1), ee.R(0, 2)}, {ee.R(1, 0), ee.R(1, 1), ee.R(1, 2)}, {ee.R(2, 0), ee.R(2, 1), ee.R(2, 2)}};
        nlohmann::json rows = nlohmann::json::array();
        for (int r = 0; r < 6; ++r) {
          std::vector<double> row(static_cast<size_t>(J.cols()));
          for (Eigen::Index k = 0; k < J.cols(); ++k) row[static_cast<size_t>(k)] = J(r, k);
          rows.push_back(row);
        }
        j["jacobian"] = rows;
        j["jacobian_rows"] = {"vx", "vy", "vz", "wx", "wy", "wz"};
        j["jacobian_columns"] = plant.dofNames();
        j.update(measuresJson(full));  // of the full 6-row J, at the top level
        j["task"] = measuresJson(task);
        j["task"]["space"] = toString(c.task);
        j["task"]["rows"] = J_task.rows();
        std::cout << j.dump(2) << "\n";
        return kExitOk;
      }
      std::cout << std::fixed << std::setprecision(5);
      std::cout << "config   " << a->config << "\n";
      if (veh) {
        std::cout << "vehicle  " << toString(veh->type()) << " base '" << c.vehicle.body << "'"
                  << (plant.vehicleLocked() ? " (locked: not in zeta)" : "") << ", nu = [";
        for (size_t i = 0; i < veh->nuNames().size(); ++i) std::cout << (i ? " " : "") << veh->nuNames()[i];
        std::cout << "]\neta      x y z = [" << eta.head<3>().transpose() << "] m, roll pitch yaw = ["
                  << eta.tail<3>().transpose() << "] rad\n";
      }
      std::cout << "arm q    ";
      for (int i = 0; i < plant.armDof(); ++i) std::cout << plant.armJointNames()[static_cast<size_t>(i)] << "=" << q[i] << " ";
      std::cout << "\nee pos   [" << ee.p.transpose() << "] m   (" << plant.endEffectorSpec().describe() << ", world frame)\n";
      std::cout << "ee rot   rotation vector [" << rv.transpose() << "] rad\n";
      std::cout << "Jacobian 6 x " << J.cols() << " over zeta (rows vx vy vz [m/s] wx wy wz [rad/s], world frame; "
                << "one column per DOF of zeta)\n";
      const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
      size_t width = 10;
      for (const auto& n : plant.dofNames()) width = std::max(width, n.size() + 1);
      std::cout << "     ";
      for (const auto& n : plant.dofNames()) std::cout << std::setw(static_cast<int>(width)) << n;
      std::cout << "\n";
      for (int r = 0; r < 6; ++r) {
        std::cout << "  " << names[r] << " ";
        for (Eigen::Index k = 0; k < J.cols(); ++k) std::cout << std::setw(static_cast<int>(width)) << J(r, k);
        std::cout << "\n";
      }
      std::cout << "singular values [" << sv.transpose() << "]\n";
      std::cout << "manipulability " << jm.manipulability << "   sigma_min " << jm.sigma_min << "   condition "
                << std::defaultfloat << std::setprecision(3) << jm.condition << std::fixed << std::setprecision(5) << "\n";
      std::cout << "task     " << toString(c.task) << " (" << J_task.rows() << " x " << J_task.cols()
                << ", what the controller solves and log.csv reports): singular values [" << task.singular_values.transpose()
                << "]\n         manipulability " << task.measures.manipulability << "   sigma_min " << task.measures.sigma_min
                << "   condition " << std::defaultfloat << std::setprecision(3) << task.measures.condition << "\n";
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
