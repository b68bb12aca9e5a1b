#include "core/tasks/vehicle_attitude_task.h"

#include <cmath>

#include "core/expects.h"
#include "core/kinematics/vehicle_pose.h"

namespace vmsim {

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

Eigen::Matrix3d rpyRatesFromAngularVelocity(const Eigen::Vector3d& rpy) {
  const double ct = std::cos(rpy[1]), tt = std::tan(rpy[1]);
  const double cp = std::cos(rpy[2]), sp = std::sin(rpy[2]);
  Eigen::Matrix3d Einv;
  Einv << cp / ct, sp / ct, 0,  //
      -sp, cp, 0,               //
      tt * cp, tt * sp, 1;
  return Einv;
}

VehicleAttitudeTask::VehicleAttitudeTask(const TaskModel& model, const std::vector<int>& axes,
                                         const Eigen::Vector3d& rpy_d, const Eigen::VectorXd& gain)
    : Task("vehicle_attitude", static_cast<int>(axes.size()), model.nzeta, gain),
      axes_(axes),
      rpy_d_(rpy_d),
      nnu_(model.nnu) {
  VMSIM_EXPECTS(model.floating && model.nnu == 6, "vehicle_attitude: a floating vehicle that moves");
  VMSIM_EXPECTS(!axes.empty() && axes.size() <= 3, "vehicle_attitude: 1 to 3 axes");
}

void VehicleAttitudeTask::update(const TaskInputs& in) {
  const Eigen::Vector3d rpy = rpyFromRotation(in.vehicle_R);
  const Eigen::Matrix3d Einv = rpyRatesFromAngularVelocity(rpy);
  // The vehicle's angular velocity over zeta: the ee Jacobian's angular rows, vehicle columns.
  const auto Jw = in.ee_jacobian->bottomRows<3>().leftCols(nnu_);
  for (size_t r = 0; r < axes_.size(); ++r) {
    const int a = axes_[r];
    const Eigen::Index i = static_cast<Eigen::Index>(r);
    error_[i] = wrapAngle(rpy_d_[a] - rpy[a]);
    jacobian_.row(i).head(nnu_).noalias() = Einv.row(a) * Jw;
  }
}

}  // namespace vmsim
