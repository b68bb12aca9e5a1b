// A floating base (e.g. an underwater vehicle): a body on a free joint with
// nu = [u v w | p q r] = [v_b; w_b], the body-frame twist of the vehicle frame (m/s, rad/s).
//   Jacobian columns: core/kinematics/floating_base_kinematics.h (floatingBaseColumns).
//   Kinematic mode: the body twist is integrated exactly on SE(3) (integrateBodyTwist).
//   Dynamic mode: VehicleVelocityController turns nu_cmd into the body-frame wrench of six
//   thruster actuators: site transmissions on a site at the vehicle origin with unit-axis
//   gears [1 0 0 0 0 0] (surge) ... [0 0 0 0 0 1] (yaw), found automatically.
#pragma once

#include <memory>

#include "sim/vehicles/vehicle.h"
#include "sim/vehicles/vehicle_velocity_controller.h"

namespace vmsim {

class FloatingBase final : public Vehicle {
 public:
  FloatingBase(const mjModel* m, const VehicleConfig& v, SimMode mode);

  void columns(const mjData* d, const Eigen::Vector3d& p_ee, Eigen::Ref<Matrix6Xd> J) const override;
  void measuredNu(const mjData* d, Eigen::Ref<Eigen::VectorXd> nu) const override;
  void integrateKinematic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu, double dt) override;
  void applyDynamic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu_cmd, double dt) override;
  void reset() override { controller_->reset(); }
  bool turnsFreely() const override { return true; }
  bool restsOnGround() const override { return false; }
  LogColumns logColumns() const override;  // + dynamic mode: wrench_surge .. wrench_yaw [N, N m]

  const std::array<Thruster, 6>& thrusters() const { return thrusters_; }
  const VehicleVelocityController& controller() const { return *controller_; }

 private:
  // nu from qvel with the vehicle's orientation R already at hand (measuredNu computes it).
  void bodyTwist(const mjData* d, const Eigen::Matrix3d& R, Eigen::Ref<Eigen::VectorXd> nu) const;

  std::array<Thruster, 6> thrusters_;
  std::unique_ptr<VehicleVelocityController> controller_;
};

}  // namespace vmsim
