// The geometric Jacobian of a DH chain by the seeds' algorithm (lecture 2, 3.2):
//   column i = [rho_i z_{i-1} x (o_E - o_{i-1}) + (1 - rho_i) z_{i-1};  rho_i z_{i-1}]
// with rho_i = 1 for revolute, 0 for prismatic joints (z_{i-1}, o_{i-1}: the frame joint i
// moves in, frame i for a modified-DH chain, core/kinematics/dh.h). 6 x n, linear rows first, world
// (base-of-chain) frame, evaluated at the end-effector (tool) point o_E.
#pragma once

#include <Eigen/Core>

#include "core/kinematics/dh.h"

namespace vmsim {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

Matrix6Xd geometricJacobian(const DhChain& chain, const Eigen::VectorXd& q);

}  // namespace vmsim
