#include "core/tasks/vehicle_heading_task.h"

#include "core/expects.h"
#include "core/kinematics/vehicle_pose.h"
#include "core/tasks/vehicle_attitude_task.h"

namespace vmsim {

VehicleHeadingTask::VehicleHeadingTask(const TaskModel& model, double yaw_d, const Eigen::VectorXd& gain)
    : Task("vehicle_heading", 1, model.nzeta, gain), yaw_d_(yaw_d), nnu_(model.nnu) {
  VMSIM_EXPECTS(model.nnu > 0, "vehicle_heading: a vehicle that moves");
}

void VehicleHeadingTask::update(const TaskInputs& in) {
  const Eigen::Vector3d x = in.vehicle_R.col(0);
  const double h2 = x.x() * x.x() + x.y() * x.y();
  error_[0] = wrapAngle(yaw_d_ - headingOf(in.vehicle_R));
  const Eigen::RowVector3d dpsi_dw(-x.x() * x.z() / h2, -x.y() * x.z() / h2, 1.0);
  jacobian_.row(0).head(nnu_).noalias() = dpsi_dw * in.ee_jacobian->bottomRows<3>().leftCols(nnu_);
}

}  // namespace vmsim
