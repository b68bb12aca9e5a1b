#include "core/kinematics/unicycle.h"

#include <cmath>

#include <Eigen/Geometry>

namespace vmsim {

UnicyclePose integrateUnicycle(const UnicyclePose& s, double v, double omega, double dt) {
  const double dpsi = omega * dt;
  // Displacement along the initial heading (f) and to its left (l):
  //   f = v dt sin(dpsi)/dpsi,  l = v dt (1 - cos(dpsi))/dpsi.
  double sinc, cosc;
  if (std::abs(dpsi) < 1e-4) {
    const double d2 = dpsi * dpsi;
    sinc = 1.0 - d2 / 6.0 + d2 * d2 / 120.0;
    cosc = dpsi / 2.0 - dpsi * d2 / 24.0;
  } else {
    sinc = std::sin(dpsi) / dpsi;
    cosc = (1.0 - std::cos(dpsi)) / dpsi;
  }
  const double f = v * dt * sinc, l = v * dt * cosc;
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  UnicyclePose out;
  out.x = s.x + c * f - sn * l;
  out.y = s.y + sn * f + c * l;
  out.psi = s.psi + dpsi;
  return out;
}

Eigen::Matrix<double, 6, 2> unicycleColumns(double psi, const Eigen::Vector3d& p_axle, const Eigen::Vector3d& p_ee) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Matrix<double, 6, 2> J;
  J.col(0) << std::cos(psi), std::sin(psi), 0, 0, 0, 0;
  J.col(1) << z.cross(p_ee - p_axle), z;
  return J;
}

WheelSpeeds wheelSpeedsFor(double v, double omega, double r, double b) {
  return {(v - omega * b / 2.0) / r, (v + omega * b / 2.0) / r};
}

Eigen::Vector2d unicycleFromWheelSpeeds(const WheelSpeeds& w, double r, double b) {
  return Eigen::Vector2d(r * (w.right + w.left) / 2.0, r * (w.right - w.left) / b);
}

}  // namespace vmsim
