// The columns of log.csv: name, unit and meaning of each, in order, for a plant and config,
// and the row writer that fills them (sized at construction; fill() does not allocate).
//   t [s]; target_x,_y,_z [m] and target_qw,_qx,_qy,_qz (its orientation, world frame);
//   ee_x,_y,_z [m] and ee_qw,_qx,_qy,_qz; pos_err [m]; ori_err [rad];
//   with a vehicle: vehicle_x,_y,_z [m], vehicle_qw,_qx,_qy,_qz (the free joint's
//     quaternion), vehicle_roll,_pitch,_yaw [rad] (eta), the measured nu as nu_<dof>
//     (floating: nu_surge, nu_sway, nu_heave [m/s], nu_roll_rate, nu_pitch_rate, nu_yaw_rate
//     [rad/s], the body twist; wheeled: nu_v_forward [m/s], nu_omega [rad/s]); wheeled:
//     vehicle_slip [m/s], wheel_angle_<joint> [rad]; dynamic mode: floating
//     wrench_surge,_sway,_heave [N], wrench_roll,_pitch,_yaw [N m] (the thrusters' body
//     wrench), wheeled wheel_cmd_<joint> [rad/s] (the wheel servos' ctrl);
//   q_<joint> [rad | m] and qdot_<joint> [rad/s | m/s] (measured) of every arm joint;
//   dynamic mode: tau_<joint> [N m | N], the low-level loop's joint torque (force);
//   zeta_<dof> for every DOF of zeta (vehicle DOFs first, with the nu_ names);
//   sigma_min, manipulability, condition of the task Jacobian; limit_scale.
// The actuator columns hold what the last physics step before t applied (0 at t = 0).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config.h"
#include "core/rate_controller.h"
#include "core/target.h"
#include "core/task_space.h"
#include "sim/plant.h"

namespace vmsim {

struct LogColumn {
  std::string name;
  std::string unit;     // "" where unitless
  std::string meaning;
};

// The log names of the vehicle's nu (surge ... / v_forward, omega), by its DOF names.
std::vector<std::string> vehicleLogNames(const Vehicle& vehicle);

class LogRow {
 public:
  LogRow(const Plant& plant, const Config& config);
  const std::vector<LogColumn>& columns() const { return columns_; }
  std::vector<std::string> names() const;
  // The values of one tick, in column order, into row (columns().size() values). nu_meas
  // and slip: the vehicle's measured nu and lateral slip at t (ignored without a vehicle).
  void fill(const Plant& plant, double t, const TargetState& target, const Frame& ee, const RateCommand& cmd,
            const Eigen::VectorXd& zeta, const Eigen::VectorXd& nu_meas, double slip, double* row) const;

 private:
  std::vector<LogColumn> columns_;
  bool dynamic_ = false;
  std::vector<int> wheel_qposadr_, wheel_actuator_;
  std::vector<int> arm_dofadr_;
};

}  // namespace vmsim
