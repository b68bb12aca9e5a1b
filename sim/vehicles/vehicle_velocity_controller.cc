#include "sim/vehicles/vehicle_velocity_controller.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vmsim {
namespace {

std::vector<int> commandedRows(const std::array<bool, 6>& commanded) {
  std::vector<int> rows;
  for (int i = 0; i < 6; ++i) {
    if (commanded[static_cast<size_t>(i)]) rows.push_back(i);
  }
  return rows;
}

ThrustAllocator makeAllocator(const ThrusterLayout& t, const std::vector<int>& rows,
                              const std::vector<double>& weights) {
  Eigen::MatrixXd B_S(static_cast<Eigen::Index>(rows.size()), t.B.cols());
  for (size_t r = 0; r < rows.size(); ++r) B_S.row(static_cast<Eigen::Index>(r)) = t.B.row(rows[r]);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(t.B.cols());
  if (!weights.empty())
    w = Eigen::Map<const Eigen::VectorXd>(weights.data(), static_cast<Eigen::Index>(weights.size()));
  return ThrustAllocator(B_S, t.lo, t.hi, w);
}

}  // namespace

VehicleVelocityController::VehicleVelocityController(const mjModel* m, int dofadr, const ThrusterLayout& thrusters,
                                                     const VelocityLoopSettings& s)
    : dofadr_(dofadr),
      thrusters_(thrusters),
      kv_(s.kv),
      ki_(s.ki),
      time_constant_(s.time_constant),
      rows_(commandedRows(s.commanded)),
      allocator_(makeAllocator(thrusters, rows_, s.weights)),
      wanted_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rows_.size()))),
      command_(Eigen::VectorXd::Zero(thrusters.B.cols())),
      thrust_(Eigen::VectorXd::Zero(thrusters.B.cols())),
      inertia_(m, {dofadr, dofadr + 1, dofadr + 2, dofadr + 3, dofadr + 4, dofadr + 5}),
      acc_(static_cast<size_t>(m->nv), 0.0) {}

void VehicleVelocityController::reset() {
  integral_.setZero();
  scaled_ = at_bound_ = false;
  scale_ = 1.0;
  max_fraction_ = 0.0;
  wrench_.setZero();
  thrust_.setZero();
}

void VehicleVelocityController::apply(mjData* d, const Vector6d& nu, const Vector6d& nu_cmd, const Eigen::Matrix3d& R,
                                      double dt) {
  const Vector6d e = nu_cmd - nu;
  for (int k = 0; k < 6; ++k) {
    if (!scaled_) integral_[k] += e[k] * dt;
  }
  const Vector6d a_nu = kv_ * e + ki_ * integral_;
  // Free-joint acceleration in qvel coordinates: linear part in the world frame.
  const Eigen::Vector3d a_lin = R * a_nu.head<3>();
  for (int k = 0; k < 3; ++k) {  // acc_'s other entries stay 0
    acc_[static_cast<size_t>(dofadr_ + k)] = a_lin[k];
    acc_[static_cast<size_t>(dofadr_ + 3 + k)] = a_nu[3 + k];
  }
  // tau = M acc, the free joint's rows only (M_vv a), as mj_mulM sums them
  std::array<mjtNum, 6> tau;
  inertia_.multiply(d, acc_.data(), tau.data());
  const Eigen::Vector3d f_world(tau[0], tau[1], tau[2]);
  Vector6d w;
  w.head<3>() = R.transpose() * f_world;
  for (int k = 0; k < 3; ++k) w[3 + k] = tau[static_cast<size_t>(3 + k)];
  wanted_full_ = w;
  for (size_t r = 0; r < rows_.size(); ++r) wanted_(static_cast<Eigen::Index>(r)) = w[rows_[r]];
  const AllocationResult res = allocator_.allocate(wanted_, command_);
  scale_ = res.scale;
  scaled_ = res.scale < 1.0;
  const double blend = time_constant_ > 0 ? 1.0 - std::exp(-dt / time_constant_) : 1.0;
  at_bound_ = false;
  for (Eigen::Index j = 0; j < thrust_.size(); ++j) {
    thrust_(j) = blend == 1.0 ? command_(j) : thrust_(j) + (command_(j) - thrust_(j)) * blend;
    d->ctrl[thrusters_.actuators[static_cast<size_t>(j)]] = thrust_(j);
    const double bound = thrust_(j) >= 0 ? thrusters_.hi(j) : thrusters_.lo(j);
    at_bound_ = at_bound_ || (thrust_(j) != 0 && thrust_(j) == bound);
    if (std::isfinite(bound) && bound != 0) max_fraction_ = std::max(max_fraction_, thrust_(j) / bound);
  }
  wrench_.noalias() = thrusters_.B * thrust_;
}

}  // namespace vmsim
