#include "core/solvers/jacobian_measures.h"

#include <cmath>
#include <limits>

namespace vmsim {

JacobianMeasures measureJacobian(const Eigen::VectorXd& s) {
  JacobianMeasures m;
  if (s.size() == 0) return m;
  m.manipulability = s.prod();
  m.sigma_min = s.minCoeff();
  m.condition = m.sigma_min > 0 ? s.maxCoeff() / m.sigma_min : std::numeric_limits<double>::infinity();
  return m;
}

JacobianMeasures JacobianMeasurer::of(const Eigen::MatrixXd& J) {
  if (J.rows() == 6 && J.cols() >= 6) return ofPoseTask(J);
  singular_values_.compute(J, &values_);
  return measureJacobian(values_);
}

JacobianMeasures JacobianMeasurer::ofPoseTask(const Eigen::MatrixXd& J) {
  TrackedExtremes::Matrix6d G;
  G.noalias() = J * J.transpose();
  TrackedExtremes::Values v;
  if (tracked_.track(G, &v)) {
    JacobianMeasures m;
    m.manipulability = v.sqrt_det;
    m.sigma_min = std::sqrt(v.lambda_min);
    m.condition = std::sqrt(v.lambda_max / v.lambda_min);
    return m;
  }
  singular_values_.computeFromGram<6>(J, G, &values_);
  seed_eig_.compute(G, Eigen::ComputeEigenvectors);  // the next call's starting vectors
  if (seed_eig_.info() == Eigen::Success)
    tracked_.seed(seed_eig_.eigenvectors().col(0), seed_eig_.eigenvectors().col(5));
  return measureJacobian(values_);
}

}  // namespace vmsim
