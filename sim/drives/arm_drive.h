// Dynamic mode's drive of the controlled arm joints, chosen once by the drive plan
// (sim/model/drive_plan.h, low_level.drive), run at every physics step between mj_step1 and
// mj_step2 with the resolved-rate command q_dot_cmd (size armDof, constant over a control
// period):
//   torque loop: JointVelocityController writes qfrc_applied (tau = qfrc_bias + M acc);
//   actuators, per joint, by the kind of its one actuator:
//     position-like: q_ref += q_dot_cmd dt (q_ref starts at the initial q), clamped to the
//                    joint range; ctrl = the ctrl at which the servo exerts no force at
//                    (q_ref, q_dot_cmd): for <position kp kv> ctrl = q_ref + (kv/kp) q_dot_cmd,
//                    so its damping does not lag the reference by kv/kp seconds; clamped to
//                    ctrlrange (q_ref follows the clamp: no wind-up);
//     velocity:      ctrl = the ctrl that commands q_dot_cmd;
//     motor:         ctrl = the torque loop's tau through gear and gain.
// The plan's disabled actuators are switched off in the model at construction.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/drives/joint_velocity_controller.h"
#include "sim/model/drive_plan.h"
#include "sim/plant.h"

namespace vmsim {

class ArmDrive {
 public:
  // Reads the initial q of the plant (after keyframe and q0).
  ArmDrive(const LowLevelConfig& config, Plant* plant, DrivePlan plan);

  const DrivePlan& plan() const { return plan_; }
  void apply(Plant* plant, const Eigen::VectorXd& qdot_cmd, double dt);

 private:
  DrivePlan plan_;
  JointVelocityController torque_loop_;
  bool needs_torque_ = false;  // the torque loop runs (torque drive, or a motor joint)
  Eigen::VectorXd q_ref_, tau_;
};

}  // namespace vmsim
