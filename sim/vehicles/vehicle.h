// The vehicle carrying the arm, as the plant sees it (docs/vehicles.md). The configuration is
// q = [eta; q_arm] with eta = [x y z | roll pitch yaw] of the vehicle frame, the
// quasi-velocities zeta = [nu; q_arm_dot]; a Vehicle supplies nu's part of everything:
// names, the Jacobian columns, exact kinematic integration, the dynamic-mode low-level
// command, the measured nu. The vehicle body has a MuJoCo free joint: qpos = [p; quat(w,x,y,z)]
// of the body frame, qvel = [world-frame linear velocity of the body origin; body-frame
// angular velocity]. Sized at construction; the per-tick calls do not allocate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/config/config.h"
#include "core/kinematics/geometric_jacobian.h"
#include "core/kinematics/vehicle_pose.h"
#include "sim/log/log_columns.h"

namespace vmsim {

// What the vehicle did over a run (present only with vehicle.type != none).
struct VehicleSummary {
  bool present = false;
  VehicleType type = VehicleType::None;
  bool locked = false;
  Vector6d final_pose = Vector6d::Zero();  // eta = [x y z roll pitch yaw] (m, rad) at the end
  double distance = 0;                     // [m] path length of the reference point, summed over control ticks
  // The vehicle kind's own fields, in summary.json order: (name with its unit, value).
  std::vector<std::pair<std::string, double>> fields;
  // A floating base's thrusters: their names, the 6 x m allocation matrix B (rows surge ..
  // yaw, N and N m per unit ctrl) and the DOFs B actuates; empty otherwise.
  std::vector<std::string> thruster_names;
  Eigen::MatrixXd allocation;
  std::string actuated_dofs;
  // The value of a field of `fields`, NaN when absent.
  double field(const std::string& name) const;
};

// One DOF of nu: its short name (zeta's DOF names, summary.json "dofs"), the name of its
// log.csv columns (nu_<log_name>, zeta_<log_name>) and its unit.
struct NuDof {
  std::string name, log_name, unit;
};

class Vehicle {
 public:
  virtual ~Vehicle() = default;

  VehicleType type() const { return type_; }
  int nnu() const { return static_cast<int>(nu_names_.size()); }
  const std::vector<std::string>& nuNames() const { return nu_names_; }
  // Spelled out for log.csv: surge ... yaw_rate (floating), v_forward, omega (wheeled).
  const std::vector<std::string>& nuLogNames() const { return nu_log_names_; }
  const std::vector<std::string>& nuUnits() const { return nu_units_; }
  int bodyId() const { return body_id_; }
  int freeQposAdr() const { return qposadr_; }
  int freeDofAdr() const { return dofadr_; }
  // Joints that belong to the vehicle (its free joint, wheels): never arm joints.
  const std::vector<int>& ownJoints() const { return own_joints_; }
  // Whether nu holds all three rotations of the body (a floating base: attitude tasks apply).
  virtual bool turnsFreely() const = 0;
  // Whether the vehicle rests on the ground (a wheeled base: a camera looks down on it).
  virtual bool restsOnGround() const = 0;

  // Body frame in the world (from qpos; no kinematics needed).
  Eigen::Vector3d position(const mjData* d) const;
  Eigen::Matrix3d rotation(const mjData* d) const;
  Vector6d pose(const mjData* d) const;  // eta
  // Sets the body frame pose (qpos only; call mj_kinematics after).
  void setPose(mjData* d, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) const;

  // The point whose motion nu describes (world): the body origin (floating), the axle
  // midpoint (wheeled). Used for the travelled distance.
  virtual Eigen::Vector3d referencePoint(const mjData* d) const { return position(d); }

  // The 6 x nnu vehicle columns of the end-effector twist Jacobian at p_ee (world).
  virtual void columns(const mjData* d, const Eigen::Vector3d& p_ee, Eigen::Ref<Matrix6Xd> J) const = 0;
  // nu from the simulated state (qpos, qvel).
  virtual void measuredNu(const mjData* d, Eigen::Ref<Eigen::VectorXd> nu) const = 0;
  // Kinematic mode: moves the vehicle by nu held constant over dt exactly (its own motion
  // model) and writes the matching qvel. qpos/qvel of the vehicle's joints only.
  virtual void integrateKinematic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu,
                                  double dt) = 0;
  // Dynamic mode, between mj_step1 and mj_step2: writes the actuator commands for nu_cmd.
  virtual void applyDynamic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu_cmd,
                            double dt) = 0;
  // Dynamic mode, every physics step between mj_step1 and mj_step2, also when locked or not
  // controlled: the vehicle's own environment forces (a floating base's hydrostatics).
  virtual void applyEnvironment(mjData*) const {}
  // Clears the low-level controller state (integrators).
  virtual void reset() {}
  // Speed of the reference point across the allowed directions [m/s] (wheeled: lateral
  // velocity of the axle midpoint, the nonholonomic constraint's violation); 0 otherwise.
  virtual double lateralSlip(const mjData*) const { return 0.0; }

  // Its log.csv columns (sim/log/log_columns.h): vehicle_x, _y, _z, vehicle_qw, _qx, _qy, _qz (the
  // free joint's quaternion), vehicle_roll, _pitch, _yaw (eta), then the measured nu
  // (nu_<log name>). A kind adds its own after these (the floating base in dynamic mode: the
  // thruster wrench; the wheeled base: vehicle_slip, wheel angles, dynamic: wheel commands).
  virtual LogColumns logColumns() const;
  // Run statistics: startRun at the initial state, sampleTick at every control tick,
  // samplePhysicsStep after every physics step (dynamic mode).
  void startRun(const mjData* d);
  void sampleTick(const mjData* d);
  void samplePhysicsStep(const mjData* d);
  // The run's summary at the final state. A kind adds its own fields (the wheeled base:
  // peak_lateral_slip_mps = max |lateralSlip| over the samples).
  virtual VehicleSummary summary(const mjData* d, bool locked) const;

 protected:
  // Keeps only the DOFs of nu at these indices (in order).
  void keepDofs(const std::vector<int>& index);
  // A kind's own run statistics: at startRun, after every physics step, at every tick.
  virtual void onStartRun() {}
  virtual void onPhysicsStep() {}
  virtual void onTick() {}
  // Resolves the body and its free joint; throws KeyError (vehicle.body). nu_meaning: of the
  // nu_ log columns.
  Vehicle(const mjModel* m, const VehicleConfig& v, SimMode mode, VehicleType type, const std::vector<NuDof>& dofs,
          std::string nu_meaning);

  VehicleType type_;
  bool dynamic_ = false;  // sim.mode dynamic
  std::vector<std::string> nu_names_, nu_log_names_, nu_units_;
  std::string nu_meaning_;
  int body_id_ = -1, joint_id_ = -1, qposadr_ = -1, dofadr_ = -1;
  std::vector<int> own_joints_;
  Eigen::Vector3d last_ref_ = Eigen::Vector3d::Zero();  // reference point at the last sample
  double distance_ = 0, peak_slip_ = 0;                 // [m], [m/s]
};

// The vehicle of the config, or nullptr for vehicle.type none. Throws KeyError naming the
// vehicle key a value of the model does not fit.
std::unique_ptr<Vehicle> makeVehicle(const mjModel* m, const VehicleConfig& v, SimMode mode);

}  // namespace vmsim
