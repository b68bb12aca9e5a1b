// A floating base (e.g. an underwater vehicle): a body on a free joint with
// nu = [u v w | p q r] = [v_b; w_b], the body-frame twist of the vehicle frame (m/s, rad/s).
//   Jacobian columns: core/kinematics/floating_base_kinematics.h (floatingBaseColumns).
//   Kinematic mode: the body twist is integrated exactly on SE(3) (integrateBodyTwist).
//   Dynamic mode: VehicleVelocityController turns nu_cmd into a body-frame wrench and
//   allocates it to the thrusters (sim/vehicles/thrusters.h: every site actuator on the
//   vehicle body, at any pose; B from the site poses and gears), found automatically.
#pragma once

#include <memory>

#include "sim/vehicles/buoyancy.h"
#include "sim/vehicles/thrusters.h"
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
  void reset() override {
    if (controller_) controller_->reset();
  }
  void applyEnvironment(mjData* d) const override;  // vehicle.buoyancy: the hull's buoyancy at r_B
  bool turnsFreely() const override;                // roll, pitch and yaw all commanded
  bool restsOnGround() const override { return false; }
  // + dynamic mode: wrench_surge .. wrench_yaw [N, N m], thrust_<actuator> [N]
  LogColumns logColumns() const override;
  // + thrusters and B; dynamic mode: thruster_saturation_ticks, max_thrust_fraction
  VehicleSummary summary(const mjData* d, bool locked) const override;

  const ThrusterLayout& thrusters() const { return thrusters_; }
  // Dynamic mode only (nullptr in kinematic mode).
  const VehicleVelocityController* controller() const { return controller_.get(); }

 protected:
  void onStartRun() override;
  void onPhysicsStep() override;
  void onTick() override;

 private:
  std::array<bool, 6> commandedDofs(const VehicleConfig& v, SimMode mode) const;
  // nu from qvel with the vehicle's orientation R already at hand (measuredNu computes it).
  void bodyTwist(const mjData* d, const Eigen::Matrix3d& R, Eigen::Ref<Eigen::VectorXd> nu) const;

  ThrusterLayout thrusters_;
  std::vector<int> dof_index_;  // the commanded DOFs (0..5 = surge .. yaw), nu's order
  bool all_six_ = true;
  std::unique_ptr<VehicleVelocityController> controller_;
  bool hydrostatics_ = false;  // vehicle.buoyancy given: hull_ replaces the COM buoyancy
  HullBuoyancy hull_;
  int saturation_ticks_ = 0;  // control ticks with a thrust at a bound in one of their steps
  bool tick_at_bound_ = false;
};

}  // namespace vmsim
