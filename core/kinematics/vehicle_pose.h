// The vehicle pose eta = [x y z | phi theta psi] of the seeds (lecture 2, 2.1): the position
// of the vehicle frame's origin [m] and its roll-pitch-yaw angles [rad], world frame, with
// R = Rz(psi) Ry(theta) Rx(phi) (the convention of rotationFromRpy in core/kinematics/rotation.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vmsim {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Roll-pitch-yaw (phi, theta, psi) [rad] of R = Rz(psi) Ry(theta) Rx(phi):
// phi, psi in (-pi, pi], theta in [-pi/2, pi/2]. At theta = +-pi/2 (gimbal lock) roll is
// set to 0 and the whole rotation about z goes into psi.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);

// eta = [p; rpy(R)] (6).
Vector6d vehiclePose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R);

// The heading psi of a ground vehicle: the angle of its forward (body x) axis projected on
// the world xy plane [rad]. Equals rpy's psi; defined separately so it stays meaningful
// when the chassis pitches a little.
double headingOf(const Eigen::Matrix3d& R);

}  // namespace vmsim
