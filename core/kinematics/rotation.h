// Rotation helpers. All matrices are proper rotations (3x3, orthonormal, det +1).
#pragma once

#include <Eigen/Geometry>

namespace vmsim {

// The rotation vector (axis * angle, angle in [0, pi]) of R: the log map of SO(3).
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R);

// Orientation error of the seeds' pose task: the rotation vector of R_d R^T, in the world
// frame. Zero when R == R_d; for small errors its derivative is w_d - w.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R);

// R from roll-pitch-yaw (rad): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);

}  // namespace vmsim
