// Task spaces of the resolved-rate controller. The full end-effector twist is 6-D
// [v; w] in the world frame (linear first); a task selects what is controlled:
//   position: sigma = p (3), pose: sigma = [p; R] with the error [p_d - p; rotvec(R_d R^T)] (6),
//   planar: sigma = (p_x, p_y) (2), the seeds' 2-link example.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/choices.h"
#include "core/kinematics/geometric_jacobian.h"

namespace vmsim {

int taskDimension(TaskSpace s);  // 3, 6 or 2

// A rigid frame in the world: position [m] and orientation.
struct Frame {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

// The rows of the 6 x n twist Jacobian J that the task controls -> J_task (m x n).
void taskJacobian(TaskSpace s, const Matrix6Xd& J, Eigen::MatrixXd* J_task);

// The task error e = sigma_d - sigma (m).
void taskError(TaskSpace s, const Frame& desired, const Frame& actual, Eigen::VectorXd* e);

// The task feedforward sigma_d_dot (m) from the desired twist [v_d; w_d] (world frame).
void taskVelocity(TaskSpace s, const Eigen::Vector3d& v_d, const Eigen::Vector3d& w_d, Eigen::VectorXd* sigma_dot);

}  // namespace vmsim
