// The MuJoCo plant: model + data, the controlled DOFs and the end-effector site.
// Quasi-velocities zeta = [nu; q_dot_arm] (nu: the vehicle's DOFs, none for a fixed base).
// The twist Jacobian is 6 x nzeta, world frame, linear rows first, at the end-effector site;
// the vehicle's nnu() columns come first (sim/vehicles/vehicle.h), then one column per arm joint.
// A locked vehicle (vehicle.lock) has no DOFs in zeta (nnu() = 0) and is held at its
// initial pose: kinematic mode never moves it; dynamic mode pins its free joint after every
// physics step (holdVehicle()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config/config.h"
#include "core/control/joint_ranges.h"
#include "core/control/target.h"
#include "core/kinematics/geometric_jacobian.h"
#include "core/kinematics/task_space.h"
#include "sim/model/end_effector.h"
#include "sim/model/keyframe.h"
#include "sim/model/mujoco_model.h"
#include "sim/step_input_recorder.h"
#include "sim/vehicles/vehicle.h"

namespace vmsim {

class ArmDrive;
class ModelCache;
struct DrivePlan;
struct LoadedModel;
struct RunBuffers;

// What Plant::step did.
struct StepReport {
  long physics_steps = 0;    // mj_step1/mj_step2 pairs run (0 in kinematic mode)
  bool unstable = false;     // MuJoCo reported an instability and reset the state
  double unstable_time = 0;  // [s] the time of the step that went unstable
};

class Plant {
 public:
  // Loads the model (MJCF or URDF file, sim/model/model_file.h, or generated from the DH
  // table), resolves the end effector (site, or body + offset) and the controlled joints
  // (model.joints, else the chain from the world or vehicle body to the end effector), sets
  // the time step and the initial state (keyframe, then vehicle.eta0, then model.q0).
  // `compiled`: that model already loaded (sim/model/model_cache.h); the plant works on a copy of it.
  // `recycle`: the cache `compiled` came from; the plant starts from a model copy and data an
  // earlier plant of that model handed back (copied into and reset: the same state as new
  // ones) and hands its own back when destroyed. Throws ConfigError / std::runtime_error.
  explicit Plant(const Config& config, const LoadedModel* compiled = nullptr, ModelCache* recycle = nullptr);
  ~Plant();

  const mjModel* model() const { return model_.get(); }
  mjModel* mutableModel() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  SimMode mode() const { return mode_; }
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
  // environment.current: the water velocity at time t into mjOption.wind (the fluid model's
  // medium velocity), for the next physics step; no-op with a zero current and amplitude.
  void setCurrent(double t);
  bool currentGiven() const { return environment_.given; }
  // The current the fluid model sees now (world frame, m/s).
  Eigen::Vector3d current() const {
    return Eigen::Vector3d(model_->opt.wind[0], model_->opt.wind[1], model_->opt.wind[2]);
  }
  const std::vector<int>& armJointIds() const { return arm_joint_ids_; }
  const std::vector<int>& armQposAddresses() const { return arm_qposadr_; }
  // The controlled arm joints' ranges (the model's limited joints; others unlimited).
  JointRanges armRanges() const;
  const std::vector<int>& armDofAddresses() const { return arm_dofadr_; }
  int siteId() const { return site_id_; }  // -1 for a body end effector
  const EndEffector& endEffectorSpec() const { return *ee_; }
  // The keyframe the run started from (id -1: none).
  const InitialKeyframe& initialKeyframe() const { return keyframe_; }
  // Hinge/slide joints left uncontrolled by the default chain (fingers, a second arm).
  const std::vector<int>& uncontrolledJoints() const { return uncontrolled_; }
  // Rewrites applied to the model file (warnings, already printed).
  const std::vector<std::string>& modelWarnings() const { return model_warnings_; }
  // Actuators that belong to the vehicle (thrusters on its body, wheel servos).
  std::vector<int> vehicleActuators() const;
  // Dynamic mode: how the arm joints are driven (low_level.drive); nullptr in kinematic mode.
  const DrivePlan* drivePlan() const;
  int targetMocapId() const { return target_mocap_; }  // -1 if the model has no target body

  // The configuration of the controlled DOFs (arm joint positions) and their velocities.
  Eigen::VectorXd armPositions() const;
  void setArmPositions(const Eigen::VectorXd& q);

  // End-effector frame (world) from the current kinematics.
  Frame endEffector() const;

  // J (6 x nzeta) at the current state; needs kinematics up to date (refreshKinematics()).
  void jacobian(Matrix6Xd* J);
  // The linear velocity of a point p (world) fixed to `body`, over zeta: Jp (3 x nzeta), world
  // frame; the same state of the kinematics as jacobian(). On `d` (the plant's own, or a
  // scratch copy with the same model).
  void pointJacobian(const mjData* d, int body, const Eigen::Vector3d& p, Eigen::Ref<Eigen::Matrix3Xd> Jp);

  // Moves the target mocap body (if any) to the given pose.
  void showTarget(const TargetState& s);

  // The start of a control tick: shows the target, refreshes kinematics and samples the
  // vehicle's run statistics (distance, slip). Dynamic mode: by the period's first mj_step1
  // (the same positions as mj_kinematics + mj_comPos, and the velocity stage of the current
  // state), which the next step() then does not repeat; changing the state in between
  // (setArmPositions, integrateKinematic) makes step() run it again.
  void beginTick(const TargetState& target);

  // Applies zeta (held constant) over one control period dt in the config's sim.mode:
  // kinematic: the positions of integrateKinematic(zeta, dt), leaving the kinematics to the
  // next beginTick (one mj_kinematics + mj_comPos per tick); dynamic: dt / timestep physics steps, each
  // mj_step1 -> the arm drive (sim/drives/arm_drive.h: torque loop or the model's actuators) and the
  // vehicle's applyDynamic -> mj_step2 -> holdVehicle(). Stops early when MuJoCo reports an
  // instability (it has then reset the state to qpos0).
  StepReport step(const Eigen::VectorXd& zeta, double dt);
  // step() appends each physics step's inputs to `r` (nullptr: off; vmsim bench's replay).
  void recordStepInputs(StepInputRecorder* r) { step_inputs_ = r; }

  // Kinematic mode: integrates zeta (constant over dt) exactly (the arm joints linearly, the
  // vehicle by its own motion model), then refreshes kinematics.
  void integrateKinematic(const Eigen::VectorXd& zeta, double dt);

  // Recomputes positions-dependent quantities (mj_kinematics + mj_comPos).
  void refreshKinematics();

  // True when qpos/qvel are finite and MuJoCo reported no bad-acceleration reset.
  bool stateIsFinite() const;

 private:
  // integrateKinematic without the kinematics: qpos, qvel (the held zeta) and time.
  void movePositions(const Eigen::VectorXd& zeta, double dt);
  // The constructor's steps, in order.
  void loadModel(const Config& c, const LoadedModel* compiled, RunBuffers* recycled);
  void makeData(RunBuffers* recycled);  // a fresh data, or the recycled one reset
  static EndEffectorSpec endEffectorSpec(const ModelConfig& mc);
  void chainArmJoints(const Config& c, const std::string& model_name);  // model.joints empty
  void namedArmJoints(const Config& c, const std::string& model_name);  // model.joints given
  void indexArmJoints();  // addresses and names of the arm joints, dof_names_
  void setInitialState(const Config& c);
  void checkInitialState(const Config& c) const;  // throws ConfigError naming the joint, value, range
  std::string initialStateSource(const Config& c) const;
  bool isVehicleJoint(int j) const;

  ModelPtr model_;
  DataPtr data_;
  ModelCache* recycle_ = nullptr;          // hands model_ and data_ back to it when destroyed
  const LoadedModel* compiled_ = nullptr;  // the model model_ is a copy of (with recycle_)
  int site_id_ = -1;
  std::unique_ptr<EndEffector> ee_;
  InitialKeyframe keyframe_;
  std::vector<int> uncontrolled_;
  std::vector<std::string> model_warnings_;
  int target_mocap_ = -1;
  std::vector<int> arm_joint_ids_, arm_qposadr_, arm_dofadr_;
  std::vector<std::string> dof_names_, arm_names_;
  std::unique_ptr<Vehicle> vehicle_;
  bool locked_ = false;
  std::vector<mjtNum> lock_qpos_;  // 7: the free joint's qpos while locked
  // 3 x nv, row-major as mj_jacSite writes them; sized once at load.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp_, jacr_;
  Matrix6Xd point_twist_;  // 6 x nnu: the vehicle's columns at a point (pointJacobian)
  std::vector<mjtNum> qvel_tmp_;
  SimMode mode_ = SimMode::Kinematic;
  StepInputRecorder* step_inputs_ = nullptr;
  EnvironmentConfig environment_;
  bool step1_done_ = false;           // beginTick ran the next physics step's mj_step1 on this state
  std::unique_ptr<ArmDrive> drive_;   // dynamic mode's drive of the arm joints (sim/drives/arm_drive.h)
  Eigen::VectorXd arm_cmd_, nu_cmd_;  // step(): zeta split, sized once
};

}  // namespace vmsim
