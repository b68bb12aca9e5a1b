#include "core/solvers/jacobian_measures.h"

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

}  // namespace vmsim
