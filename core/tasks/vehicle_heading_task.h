// Vehicle heading (floating or wheeled base): the angle psi of the vehicle's forward (body x)
// axis x = R e_x projected on the world xy plane (core/kinematics/vehicle_pose.h headingOf) toward psi_d:
//   e = wrap(psi_d - psi) (1),  psi = atan2(x_y, x_x),  x_dot = w x x, so
//   psi_dot = [-x_x x_z, -x_y x_z, x_x^2 + x_y^2] / (x_x^2 + x_y^2) . w,
//   J = that row times J_w (the vehicle's world angular velocity over zeta, as in
//   vehicle_attitude). For a level vehicle psi_dot = w_z (the wheeled base's omega).
#pragma once

#include "core/tasks/task.h"

namespace vmsim {

class VehicleHeadingTask final : public Task {
 public:
  VehicleHeadingTask(const TaskModel& model, double yaw_d, const Eigen::VectorXd& gain);
  void update(const TaskInputs& in) override;

 private:
  double yaw_d_;
  int nnu_;
};

}  // namespace vmsim
