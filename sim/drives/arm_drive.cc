#include "sim/drives/arm_drive.h"

#include <algorithm>

namespace vmsim {

ArmDrive::ArmDrive(const LowLevelConfig& config, Plant* plant, DrivePlan plan)
    : plan_(std::move(plan)),
      torque_loop_(config, *plant),
      q_ref_(plant->armPositions()),
      tau_(Eigen::VectorXd::Zero(plant->armDof())) {
  disableActuators(plant->mutableModel(), plan_.disabled);
  needs_torque_ = !plan_.use_actuators || std::find(plan_.joint_kind.begin(), plan_.joint_kind.end(),
                                                    ActuatorKind::Motor) != plan_.joint_kind.end();
}

void ArmDrive::apply(Plant* plant, const Eigen::VectorXd& qdot_cmd, double dt) {
  if (!plan_.use_actuators) {
    torque_loop_.apply(plant, qdot_cmd, dt);
    return;
  }
  const mjModel* m = plant->model();
  mjData* d = plant->data();
  if (needs_torque_) torque_loop_.torques(plant, qdot_cmd, dt, &tau_);
  const std::vector<int>& joints = plant->armJointIds();
  for (size_t i = 0; i < joints.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const int a = plan_.joint_actuator[i];
    const int j = joints[i];
    double ctrl = 0;
    switch (plan_.joint_kind[i]) {
      case ActuatorKind::Position: {
        double q = q_ref_[k] + qdot_cmd[k] * dt;
        if (m->jnt_limited[j]) q = std::clamp(q, m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
        ctrl = positionCtrl(m, a, q, qdot_cmd[k]);
        if (m->actuator_ctrllimited[a]) {
          const double c = std::clamp(ctrl, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
          if (c != ctrl) q = positionForCtrl(m, a, c, qdot_cmd[k]);
          ctrl = c;
        }
        q_ref_[k] = q;
        break;
      }
      case ActuatorKind::Velocity: ctrl = velocityCtrl(m, a, qdot_cmd[k]); break;
      case ActuatorKind::Motor: ctrl = motorCtrl(m, a, tau_[k]); break;
      case ActuatorKind::Other: break;  // not in a plan that uses the actuators
    }
    if (m->actuator_ctrllimited[a])
      ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    d->ctrl[a] = ctrl;
  }
}

}  // namespace vmsim
