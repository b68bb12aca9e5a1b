// What one control tick computed, for observers (sim/experiment.h) and log columns
// (sim/log/log_columns.h): the state at time t, before the command is applied.
#pragma once

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/control/rate_controller.h"
#include "core/control/target.h"
#include "core/kinematics/task_space.h"
#include "core/solvers/solver.h"

namespace vmsim {

struct TickRecord {
  long index = 0;  // k: t = k * timestep * control_every
  double t = 0;    // [s]
  TargetState target;
  Frame ee;
  double pos_err = 0;                     // |p_d - p| [m]
  double ori_err = 0;                     // |rotvec(R_d R^T)| [rad]
  const Eigen::VectorXd* zeta = nullptr;  // nzeta, after limits
  double limit_scale = 1;                 // factor applied by the velocity limits (1 = none)
  SolveStatus status = SolveStatus::Ok;
  bool saturated = false;
  bool range_guard_acted = false;        // the joint-range guarantee reduced this tick's command
  bool clearance_guard_acted = false;    // the altitude / clearance guarantee scaled it (sim/clearance_guard.h)
  double joint_margin = 0;               // closest arm joint to a range end [rad | m] (inf: no ranges)
  const mjData* data = nullptr;          // the simulation state at t (MuJoCo's, world frame)
  RateController* controller = nullptr;  // the controller of this tick (null: a replayed log)
};

}  // namespace vmsim
