// Measures of how close a Jacobian (m x n) is to a singularity, from its singular values
// sigma_1 >= ... >= sigma_k, k = min(m, n):
//   manipulability w = sqrt(det(J J^T)) = prod sigma_i (for m <= n), smallest singular value,
//   condition number sigma_1 / sigma_k (+inf when sigma_k = 0).
#pragma once

#include <Eigen/Core>

namespace vmsim {

struct JacobianMeasures {
  double manipulability = 0.0;
  double sigma_min = 0.0;
  double condition = 0.0;
};

JacobianMeasures measureJacobian(const Eigen::VectorXd& singular_values);

}  // namespace vmsim
