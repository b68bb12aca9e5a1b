#include "core/kinematics/floating_base_kinematics.h"

#include <cmath>

#include <Eigen/Geometry>

namespace vmsim {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

Matrix6d floatingBaseColumns(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_b, const Eigen::Vector3d& p_ee) {
  Matrix6d J;
  J.topLeftCorner<3, 3>() = R;
  J.topRightCorner<3, 3>() = -skew(p_ee - p_b) * R;
  J.bottomLeftCorner<3, 3>().setZero();
  J.bottomRightCorner<3, 3>() = R;
  return J;
}

void integrateBodyTwist(const Eigen::Vector3d& v_b, const Eigen::Vector3d& w_b, double dt, Eigen::Matrix3d* R,
                        Eigen::Vector3d* p) {
  const Eigen::Vector3d phi = w_b * dt;
  const double theta = phi.norm();
  const Eigen::Matrix3d S = skew(phi);
  double a, b;  // (1 - cos)/theta^2, (theta - sin)/theta^3
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    a = (1.0 - std::cos(theta)) / (theta * theta);
    b = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  const Eigen::Matrix3d V = Eigen::Matrix3d::Identity() + a * S + b * S * S;
  const Eigen::Matrix3d dR =
      theta > 0 ? Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix() : Eigen::Matrix3d::Identity();
  *p += (*R) * (V * (v_b * dt));
  *R = (*R) * dR;
}

}  // namespace vmsim
