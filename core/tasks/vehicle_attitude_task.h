// Vehicle attitude (floating base): selected roll-pitch-yaw angles of the vehicle frame
// toward rpy_d (R = Rz(psi) Ry(theta) Rx(phi), core/kinematics/vehicle_pose.h), e.g. levelling the hull:
//   e = rpy_d - rpy (selected rows; yaw wrapped to (-pi, pi]),
//   J = rows of E(rpy)^-1 J_w,  J_w = the vehicle's angular velocity over zeta (3 x n, world)
//   = the angular rows of the ee Jacobian's vehicle columns (arm joints do not turn the hull),
//   with E^-1: phi_dot = (c_psi w_x + s_psi w_y) / c_theta, theta_dot = -s_psi w_x + c_psi w_y,
//   psi_dot = w_z + tan(theta) (c_psi w_x + s_psi w_y). Singular at theta = +-pi/2.
#pragma once

#include <vector>

#include "core/tasks/task.h"

namespace vmsim {

class VehicleAttitudeTask final : public Task {
 public:
  // axes: indices into (roll, pitch, yaw), distinct, 1..3 of them; rpy_d [rad].
  VehicleAttitudeTask(const TaskModel& model, const std::vector<int>& axes, const Eigen::Vector3d& rpy_d,
                      const Eigen::VectorXd& gain);
  void update(const TaskInputs& in) override;

 private:
  std::vector<int> axes_;
  Eigen::Vector3d rpy_d_;
  int nnu_;
};

// The 3 x 3 map from the world angular velocity to the roll-pitch-yaw rates at rpy.
Eigen::Matrix3d rpyRatesFromAngularVelocity(const Eigen::Vector3d& rpy);

// a wrapped to (-pi, pi] [rad].
double wrapAngle(double a);

}  // namespace vmsim
