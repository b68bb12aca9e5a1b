#include "core/kinematics/task_space.h"

#include "core/kinematics/rotation.h"

namespace vmsim {

int taskDimension(TaskSpace s) {
  switch (s) {
    case TaskSpace::Position: return 3;
    case TaskSpace::Pose: return 6;
    case TaskSpace::Planar: return 2;
  }
  return 0;
}

void taskJacobian(TaskSpace s, const Matrix6Xd& J, Eigen::MatrixXd* J_task) {
  const int m = taskDimension(s);
  *J_task = J.topRows(m);  // position: v rows, pose: all, planar: v_x, v_y
}

void taskError(TaskSpace s, const Frame& d, const Frame& a, Eigen::VectorXd* e) {
  e->resize(taskDimension(s));
  const Eigen::Vector3d dp = d.p - a.p;
  switch (s) {
    case TaskSpace::Position: *e = dp; break;
    case TaskSpace::Pose: *e << dp, orientationError(d.R, a.R); break;
    case TaskSpace::Planar: *e = dp.head<2>(); break;
  }
}

void taskVelocity(TaskSpace s, const Eigen::Vector3d& v_d, const Eigen::Vector3d& w_d, Eigen::VectorXd* sd) {
  sd->resize(taskDimension(s));
  switch (s) {
    case TaskSpace::Position: *sd = v_d; break;
    case TaskSpace::Pose: *sd << v_d, w_d; break;
    case TaskSpace::Planar: *sd = v_d.head<2>(); break;
  }
}

}  // namespace vmsim
