#include "sim/drives/joint_velocity_controller.h"

#include <algorithm>

namespace vmsim {

JointVelocityController::JointVelocityController(const LowLevelConfig& config, const Plant& plant)
    : config_(config),
      integral_(Eigen::VectorXd::Zero(plant.armDof())),
      applied_(Eigen::VectorXd::Zero(plant.armDof())),
      inertia_(plant.model(), plant.armDofAddresses()),
      acc_(static_cast<size_t>(plant.model()->nv), 0.0),
      tau_(static_cast<size_t>(plant.armDof()), 0.0) {}

void JointVelocityController::reset() { integral_.setZero(); }

void JointVelocityController::apply(Plant* plant, const Eigen::VectorXd& qdot_cmd, double dt) {
  torques(plant, qdot_cmd, dt, &applied_);
  const std::vector<int>& dofs = plant->armDofAddresses();
  for (size_t i = 0; i < dofs.size(); ++i)
    plant->data()->qfrc_applied[dofs[i]] = applied_[static_cast<Eigen::Index>(i)];
}

void JointVelocityController::torques(Plant* plant, const Eigen::VectorXd& qdot_cmd, double dt, Eigen::VectorXd* out) {
  mjData* d = plant->data();
  const std::vector<int>& dofs = plant->armDofAddresses();
  for (size_t i = 0; i < dofs.size(); ++i) {  // acc_'s other entries stay 0
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const double err = qdot_cmd[k] - d->qvel[dofs[i]];
    integral_[k] += err * dt;
    acc_[static_cast<size_t>(dofs[i])] = config_.kv * err + config_.ki * integral_[k];
  }
  // tau = M(q) acc (+ bias): the desired acceleration mapped through the mass matrix (the
  // arm's rows only, as mj_mulM sums them).
  inertia_.multiply(d, acc_.data(), tau_.data());
  for (size_t i = 0; i < dofs.size(); ++i) {
    const int dof = dofs[i];
    double tau = tau_[i];
    if (config_.gravity_compensation) tau += d->qfrc_bias[dof];
    (*out)[static_cast<Eigen::Index>(i)] = std::clamp(tau, -config_.torque_limit, config_.torque_limit);
  }
}

}  // namespace vmsim
