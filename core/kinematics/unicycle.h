// The differential-drive (unicycle) model of a wheeled base. Quasi-velocities nu = (v, omega):
// forward speed of the axle midpoint A along the heading [m/s] and yaw rate [rad/s]; the
// nonholonomic constraint forbids lateral velocity. The base moves in the world xy plane;
// heading psi is the angle of the forward axis from world x [rad].
#pragma once

#include <Eigen/Core>

namespace vmsim {

struct UnicyclePose {
  double x = 0, y = 0;  // axle midpoint [m], world frame
  double psi = 0;       // heading [rad]
};

// Exact integration of (v, omega) held constant over dt [s]:
//   omega != 0: an arc of radius v/omega,
//     x' = x + v/omega (sin(psi + omega dt) - sin psi),  y' = y - v/omega (cos(psi + omega dt) - cos psi)
//   omega = 0: a straight line (the same formula's limit; a series is used for small omega dt).
UnicyclePose integrateUnicycle(const UnicyclePose& pose, double v, double omega, double dt);

// The (v, omega) columns of the end-effector twist Jacobian (6 x 2, world frame, linear rows
// first) for a point p_ee carried along (the arm held still), A = axle midpoint (world):
//   v:     [h; 0],                   h = [cos psi, sin psi, 0]
//   omega: [z x (p_ee - p_A); z],    z = [0, 0, 1]
Eigen::Matrix<double, 6, 2> unicycleColumns(double psi, const Eigen::Vector3d& p_axle, const Eigen::Vector3d& p_ee);

// Wheel speeds [rad/s] for (v, omega) with wheel radius r [m] and track width b [m]
// (distance between the wheel contact points):  omega_L,R = (v -/+ omega b / 2) / r.
struct WheelSpeeds {
  double left = 0, right = 0;
};
WheelSpeeds wheelSpeedsFor(double v, double omega, double wheel_radius, double track_width);

// The inverse map: v = r (omega_R + omega_L) / 2, omega = r (omega_R - omega_L) / b.
Eigen::Vector2d unicycleFromWheelSpeeds(const WheelSpeeds& w, double wheel_radius, double track_width);

}  // namespace vmsim
