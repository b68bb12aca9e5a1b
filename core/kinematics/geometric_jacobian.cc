#include "core/kinematics/geometric_jacobian.h"

namespace vmsim {

Matrix6Xd geometricJacobian(const DhChain& chain, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> T = chain.frames(q);
  const int n = chain.dof();
  const Eigen::Vector3d o_E = T.back().translation();
  Matrix6Xd J(6, n);
  for (int i = 0; i < n; ++i) {
    // Joint i+1 (1-based) moves about/along z of frame i (standard) or i+1 (modified).
    const size_t f = static_cast<size_t>(chain.jointFrameIndex(i));
    const Eigen::Vector3d z = T[f].linear().col(2);
    const Eigen::Vector3d o = T[f].translation();
    if (chain.rows()[static_cast<size_t>(i)].type == JointType::Revolute) {
      J.col(i) << z.cross(o_E - o), z;
    } else {
      J.col(i) << z, Eigen::Vector3d::Zero();
    }
  }
  return J;
}

}  // namespace vmsim
