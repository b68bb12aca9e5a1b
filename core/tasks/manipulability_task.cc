#include "core/tasks/manipulability_task.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/expects.h"

namespace vmsim {

double manipulabilityGradient(TaskSpace space, const Eigen::Ref<const Matrix6Xd>& J, const std::vector<bool>& revolute,
                              Eigen::VectorXd* grad) {
  const Eigen::Index n = J.cols();
  const int m = taskDimension(space);  // the task rows are the first m rows of the twist
  grad->setZero(n);
  const Eigen::MatrixXd Jt = J.topRows(m);
  const Eigen::MatrixXd A = Jt * Jt.transpose();
  const double det = A.determinant();
  if (!(det > 1e-24)) return det > 0 ? std::sqrt(det) : 0.0;
  const double w = std::sqrt(det);
  const Eigen::MatrixXd P = A.ldlt().solve(Jt);  // (J_t J_t^T)^-1 J_t, m x n
  Eigen::VectorXd dJ(6);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d zk = J.col(k).tail<3>();
    double s = 0;
    for (Eigen::Index c = 0; c < n; ++c) {
      const Eigen::Vector3d v = J.col(c).head<3>(), om = J.col(c).tail<3>();
      if (k <= c) {
        if (!revolute[static_cast<size_t>(k)]) continue;
        dJ << zk.cross(v), zk.cross(om);
      } else {
        dJ << om.cross(J.col(k).head<3>()), Eigen::Vector3d::Zero();
      }
      s += P.col(c).dot(dJ.head(m));
    }
    (*grad)[k] = w * s;
  }
  return w;
}

ManipulabilityTask::ManipulabilityTask(const TaskModel& model, TaskSpace space, const Eigen::VectorXd& gain)
    : Task("manipulability", model.narm(), model.nzeta, gain),
      space_(space),
      revolute_(model.revolute),
      nnu_(model.nnu) {
  VMSIM_EXPECTS(static_cast<int>(revolute_.size()) == model.narm(), "manipulability: one joint type per arm joint");
  jacobian_.rightCols(model.narm()).setIdentity();
}

void ManipulabilityTask::update(const TaskInputs& in) {
  // x = K e with e = grad_q w
  w_ = manipulabilityGradient(space_, in.ee_jacobian->rightCols(in.ee_jacobian->cols() - nnu_), revolute_, &error_);
}

}  // namespace vmsim
