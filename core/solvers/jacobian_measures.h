// Measures of how close a Jacobian (m x n) is to a singularity, from its singular values
// sigma_1 >= ... >= sigma_k, k = min(m, n):
//   manipulability w = sqrt(det(J J^T)) = prod sigma_i (for m <= n), smallest singular value,
//   condition number sigma_1 / sigma_k (+inf when sigma_k = 0).
// The one way vmsim computes the logged measures (log.csv's sigma_min, manipulability,
// condition and summary.json's min_sigma_min): JacobianMeasurer on the ee task Jacobian.
#pragma once

#include <Eigen/Core>

#include "core/solvers/singular_values.h"
#include "core/solvers/tracked_extremes.h"

namespace vmsim {

struct JacobianMeasures {
  double manipulability = 0.0;
  double sigma_min = 0.0;
  double condition = 0.0;
};

JacobianMeasures measureJacobian(const Eigen::VectorXd& singular_values);

// The measures of a Jacobian from its singular values (core/solvers/singular_values.h), with
// buffers reused: after the first call of a size, of() does not allocate. A 6 x n Jacobian
// (n >= 6, a pose task) seen call after call along a run: its extreme eigenvalues of J J^T
// tracked and certified to 1e-10 (core/solvers/tracked_extremes.h), the full computation only
// where they cannot be certified.
class JacobianMeasurer {
 public:
  JacobianMeasures of(const Eigen::MatrixXd& J);

 private:
  JacobianMeasures ofPoseTask(const Eigen::MatrixXd& J);  // J 6 x n, n >= 6
  SingularValues singular_values_;
  Eigen::VectorXd values_;
  TrackedExtremes tracked_;
  Eigen::SelfAdjointEigenSolver<TrackedExtremes::Matrix6d> seed_eig_;
};

}  // namespace vmsim
