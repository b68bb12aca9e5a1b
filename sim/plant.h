// The MuJoCo plant: model + data, the controlled DOFs and the end-effector site.
// Quasi-velocities zeta = [nu; q_dot_arm] (nu: the vehicle's DOFs, none for a fixed base).
// The twist Jacobian is 6 x nzeta, world frame, linear rows first, at the end-effector site.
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

namespace vmsim {

class Plant {
 public:
  // Loads the model (MJCF file, or generated from the DH table), resolves the site and
  // joints by name, sets the time step and q0. Throws ConfigError / std::runtime_error.
  explicit Plant(const Config& config);

  const mjModel* model() const { return model_.get(); }
  mjModel* mutableModel() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  int nzeta() const { return static_cast<int>(dof_names_.size()); }
  int armDof() const { return static_cast<int>(arm_dofadr_.size()); }
  const std::vector<std::string>& dofNames() const { return dof_names_; }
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

  // Kinematic mode: integrates zeta (constant over dt) exactly, then refreshes kinematics.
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
  std::vector<std::string> dof_names_;
  // 3 x nv, row-major as mj_jacSite writes them; sized once at load.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp_, jacr_;
  std::vector<mjtNum> qvel_tmp_;
};

}  // namespace vmsim
