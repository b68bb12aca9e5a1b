#include "core/kinematics/vehicle_pose.h"

#include <cmath>

namespace vmsim {

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R) {
  // R = Rz(psi) Ry(theta) Rx(phi):  R(2,0) = -sin(theta),
  // R(2,1) = cos(theta) sin(phi), R(2,2) = cos(theta) cos(phi),
  // R(1,0) = sin(psi) cos(theta), R(0,0) = cos(psi) cos(theta).
  // theta from atan2 (asin loses half the digits near +-pi/2).
  const double cos_theta = std::hypot(R(0, 0), R(1, 0));
  const double theta = std::atan2(-R(2, 0), cos_theta);
  if (cos_theta < 1e-12) {
    // Gimbal lock: only psi - phi (theta = +pi/2) or psi + phi (theta = -pi/2) is defined.
    const double psi = std::atan2(-R(0, 1), R(1, 1));
    return Eigen::Vector3d(0.0, theta, psi);
  }
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), theta, std::atan2(R(1, 0), R(0, 0)));
}

Vector6d vehiclePose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Vector6d eta;
  eta << p, rpyFromRotation(R);
  return eta;
}

double headingOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace vmsim
