// A differential-drive wheeled base: a chassis on a free joint with two driven wheel hinges
// (real contacts with the floor) and casters. nu = (v, omega): forward speed of the axle
// midpoint A [m/s] and yaw rate [rad/s]; no lateral velocity (nonholonomic).
//   Jacobian columns: core/kinematics/unicycle.h (unicycleColumns) at the chassis heading psi.
//   Kinematic mode: the unicycle model integrated exactly (an arc for omega != 0) for A;
//   the chassis turns about world z, keeps its height, roll and pitch; the wheels turn by
//   their speed times dt (no slip by construction).
//   Dynamic mode: wheel speeds omega_L,R = (v -/+ omega b/2) / r, tracked by each wheel's
//   <velocity> servo (torque = kv (ctrl - qdot)) with an integral loop around it:
//   ctrl = omega_des + wheel_ki integral(omega_des - omega) dt (frozen while the servo is at
//   its torque limit). The chassis moves only through the wheels' friction with the floor.
// Wheel bodies must be children of the chassis with hinge axes along the chassis y axis.
#pragma once

#include <array>

#include "core/kinematics/unicycle.h"
#include "sim/vehicles/vehicle.h"

namespace vmsim {

class WheeledBase final : public Vehicle {
 public:
  WheeledBase(const mjModel* m, const VehicleConfig& v, SimMode mode);
  bool turnsFreely() const override { return false; }
  bool restsOnGround() const override { return true; }

  Eigen::Vector3d referencePoint(const mjData* d) const override;  // axle midpoint A
  void columns(const mjData* d, const Eigen::Vector3d& p_ee, Eigen::Ref<Matrix6Xd> J) const override;
  void measuredNu(const mjData* d, Eigen::Ref<Eigen::VectorXd> nu) const override;
  void integrateKinematic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu, double dt) override;
  void applyDynamic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu_cmd, double dt) override;
  void reset() override { integral_ = {0, 0}; }
  double lateralSlip(const mjData* d) const override;
  // + vehicle_slip [m/s], wheel_angle_<joint> [rad], dynamic mode: wheel_cmd_<joint> [rad/s]
  LogColumns logColumns() const override;
  VehicleSummary summary(const mjData* d, bool locked) const override;  // + peak_lateral_slip_mps

  double wheelRadius() const { return radius_; }
  double trackWidth() const { return track_; }
  // Wheel speeds [rad/s, forward positive] from qvel: [left, right].
  WheelSpeeds wheelSpeeds(const mjData* d) const;
  // World velocity of the axle midpoint from qvel [m/s].
  Eigen::Vector3d axleVelocity(const mjData* d) const;

 private:
  struct Wheel {
    std::string name;  // the hinge joint's
    int joint = -1, qposadr = -1, dofadr = -1, actuator = -1;
    double sign = 1;  // +1 if the hinge axis is +y of the chassis (forward = positive qvel)
    double gear = 1;  // actuator gear: ctrl = gear * qdot_desired
  };
  std::array<Wheel, 2> wheels_;                       // left, right
  Eigen::Vector3d axle_c_ = Eigen::Vector3d::Zero();  // A in the chassis frame [m]
  double radius_ = 0, track_ = 0;
  double wheel_ki_ = 0;                   // [1/s]
  std::array<double, 2> integral_{0, 0};  // [rad], per wheel
};

}  // namespace vmsim
