// Kinematics of a floating base (e.g. an underwater vehicle) with quasi-velocities
// nu = [v_b; w_b] (6): the body-frame twist of the vehicle frame B, v_b = R^T p_b_dot [m/s]
// (velocity of B's origin), w_b = body-frame angular velocity [rad/s] (R_dot = R [w_b]x).
// R (3x3) and p_b (3) are B's orientation and origin in the world frame.
#pragma once

#include <Eigen/Core>

namespace vmsim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The vehicle columns of the end-effector twist Jacobian (6 x 6, world frame, linear rows
// first) for a point p_ee rigidly carried along (the arm held still):
//   v_ee = R v_b + (R w_b) x (p_ee - p_b)  ->  [ R   -[p_ee - p_b]x R ]
//   w_ee = R w_b                           ->  [ 0    R               ]
Matrix6d floatingBaseColumns(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_b, const Eigen::Vector3d& p_ee);

// Exact integration of a body twist held constant over dt [s] (the exponential map of SE(3)):
//   T(t + dt) = T(t) exp(dt [v_b; w_b]^),  phi = w_b dt, theta = |phi|:
//   R' = R exp([phi]x),  p' = p + R V(phi) v_b dt,
//   V = I + (1 - cos theta)/theta^2 [phi]x + (theta - sin theta)/theta^3 [phi]x^2.
// Series are used for small theta, so the map is smooth through w_b = 0.
void integrateBodyTwist(const Eigen::Vector3d& v_b, const Eigen::Vector3d& w_b, double dt, Eigen::Matrix3d* R,
                        Eigen::Vector3d* p);

// [a]x: the cross-product matrix, [a]x b = a x b.
Eigen::Matrix3d skew(const Eigen::Vector3d& a);

}  // namespace vmsim
