// The MuJoCo plant: model + data, the controlled DOFs and the end-effector site.
// Quasi-velocities zeta = [nu; q_dot_arm] (nu: the vehicle's DOFs, none for a fixed base).
// The twist Jacobian is 6 x nzeta, world frame, linear rows first, at the end-effector site;
// the vehicle's nnu() columns come first (sim/vehicle.h), then one column per arm joint.
// A locked vehicle (vehicle.lock) has no DOFs in zeta (nnu() = 0) and is held at its
// initial pose: kinematic mode never moves it; dynamic mode pins its free joint after every
// physics step (holdVehicle()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config.h"
#include "core/geometric_jacobian.h"
#include "core/target.h"
#include "core/task_space.h"
#include "sim/mujoco_model.h"
#include "sim/vehicle.h"

namespace vmsim {

class Plant {
 public:
  // Loads the model (MJCF file, or generated from the DH table; or copies `compiled`, that
  // model already compiled: sim/model_cache.h), resolves the site and joints by name, sets
  // the time step and q0. Throws ConfigError / std::runtime_error.
  explicit Plant(const Config& config, const mjModel* compiled = nullptr);

  const mjModel* model() const { return model_.get(); }
  mjModel* mutableModel() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  int nzeta() const { return static_cast<int>(dof_names_.size()); }
  int armDof() const { return static_cast<int>(arm_dofadr_.size()); }
  // Vehicle DOFs in zeta: vehicle->nnu(), or 0 without a vehicle or when it is locked.
  int nnu() const { return nzeta() - armDof(); }
  const std::vector<std::string>& dofNames() const { return dof_names_; }  // [nu names; arm joints]
  const std::vector<std::string>& armJointNames() const { return arm_names_; }
  // The vehicle (nullptr for a fixed base), and whether it is locked.
  const Vehicle* vehicle() const { return vehicle_.get(); }
  Vehicle* vehicle() { return vehicle_.get(); }
  bool vehicleLocked() const { return vehicle_ && locked_; }
  // Dynamic mode with a locked vehicle: restores its free joint to the lock pose and zeroes
  // its velocity (an infinitely stiff clamp). No-op otherwise.
  void holdVehicle();
  const std::vector<int>& armQposAddresses() const { return arm_qposadr_; }
  const std::vector<int>& armDofAddresses() const { return arm_dofadr_; }
  int siteId() const { return site_id_; }
  int targetMocapId() const { return target_mocap_; }  // -1 if the model has no target body

  // The configuration of the controlled DOFs (arm joint positions) and their velocities.
  Eigen::VectorXd armPositions() const;
  Eigen::VectorXd armVelocities() const;
  void setArmPositions(const Eigen::VectorXd& q);

  // End-effector frame (world) from the current kinematics.
  Frame endEffector() const;

  // J (6 x nzeta) at the current state; needs kinematics up to date (refreshKinematics()).
  void jacobian(Matrix6Xd* J);

  // Moves the target mocap body (if any) to the given pose.
  void showTarget(const TargetState& s);

  // Kinematic mode: integrates zeta (constant over dt) exactly (the arm joints linearly, the
  // vehicle by its own motion model), then refreshes kinematics.
  void integrateKinematic(const Eigen::VectorXd& zeta, double dt);

  // Recomputes positions-dependent quantities (mj_kinematics + mj_comPos).
  void refreshKinematics();


  // True when qpos/qvel are finite and MuJoCo reported no bad-acceleration reset.
  bool stateIsFinite() const;

 private:
  ModelPtr model_;
  DataPtr data_;
  int site_id_ = -1;
  int target_mocap_ = -1;
  std::vector<int> arm_joint_ids_, arm_qposadr_, arm_dofadr_;
  std::vector<std::string> dof_names_, arm_names_;
  std::unique_ptr<Vehicle> vehicle_;
  bool locked_ = false;
  std::vector<mjtNum> lock_qpos_;  // 7: the free joint's qpos while locked
  // 3 x nv, row-major as mj_jacSite writes them; sized once at load.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp_, jacr_;
  std::vector<mjtNum> qvel_tmp_;
};

}  // namespace vmsim
