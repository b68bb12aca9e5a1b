// One control tick of resolved-rate motion control, independent of the simulator, as a stack
// of tasks in priority order (core/tasks/, docs/task_priority.md):
//   each task: e_i, J_i, x_i = sigma_i,d_dot + K_i e_i -> the priority scheme
//   (core/control/task_priority.h) -> zeta -> velocity limits -> the joint-range guarantee.
// A stack of the ee task alone is the seeds' law zeta = J# (sigma_d_dot + K e) (lecture 2),
// computed as the one-level case of the scheme.
// Takes typed parameters only; the config layer (sim/controller_setup.h) builds them from a
// config and checks every value with the user's file and line; here they are asserted.
// Sized once (nzeta n), every row count of a set-based task included: tick() does not
// allocate (tests/no_alloc).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/joint_limit_guard.h"
#include "core/control/joint_ranges.h"
#include "core/control/target.h"
#include "core/control/task_priority.h"
#include "core/kinematics/task_space.h"
#include "core/solvers/solver.h"
#include "core/tasks/task_params.h"
#include "core/tasks/task_stack.h"

namespace vmsim {

struct RateControllerSettings {
  TaskSpace task = TaskSpace::Position;  // the ee task's space
  SolverMethod method = SolverMethod::Dls;
  SolverOptions solver;                                      // weights: none, or one per DOF of zeta (wdls)
  Eigen::VectorXd gain = Eigen::VectorXd::Constant(1, 2.0);  // ee task: 1 entry or one per task row, >= 0 [1/s]
  bool feedforward = true;
  bool open_loop = false;
  Eigen::VectorXd speed_limit;                  // none, or one per DOF of zeta, > 0 [rad/s | m/s]
  std::vector<TaskParams> tasks{TaskParams{}};  // the stack, highest first: exactly one ee task
  PriorityScheme priority = PriorityScheme::Recursive;
  TaskModel model;              // nnu, floating, q0 and joint types of the n_arm arm joints
  JointRanges ranges;           // of the n_arm arm joints (JointRanges::unlimited: none)
  bool range_guarantee = true;  // the hard range guarantee (where a joint is limited)
  double braking_time = 0;      // [s] guarantee horizon beyond the control period (dynamic mode)
  double range_band = 0;        // [rad | m] the guarantee keeps the reference this far inside (dynamic mode)
};

struct RateCommand {
  Eigen::VectorXd zeta;                  // n, after limits
  Eigen::VectorXd error;                 // m, e = sigma_d - sigma of the ee task
  double pos_err = 0;                    // |position part of the 6-D error| [m]
  double ori_err = 0;                    // |rotation vector of R_d R^T| [rad]
  double limit_scale = 1;                // factor applied by the velocity limits (1 = none)
  bool range_guard_acted = false;        // the joint-range guarantee reduced the command
  SolveStatus status = SolveStatus::Ok;  // of the ee task's level
};

class RateController {
 public:
  // nzeta = settings.model.nnu + n_arm.
  RateController(const RateControllerSettings& settings, int nzeta);
  // in: J (6 x n twist Jacobian, world, linear first, at the ee), ee frame, target, arm
  // positions, vehicle orientation; dt: the control period [s] the command is held for.
  const RateCommand& tick(const TaskInputs& in, double dt);
  int taskDim() const { return m_; }
  // The last tick's ee task Jacobian (m x n): what the singular-value measures are of.
  const Eigen::MatrixXd& eeJacobian() const { return stack_.ee->jacobian(); }
  // The ee task: the last tick's e (error()), J and sigma_d_dot (feedforward()).
  const Task& eeTask() const { return *stack_.ee; }

  // The stack, for logs: names, error norms, active rows of set-based tasks.
  const std::vector<Task*>& tasks() const { return stack_.tasks; }
  bool guaranteeOn() const { return guard_.active() && s_.range_guarantee; }
  const JointRanges& ranges() const { return s_.ranges; }
  const TaskPriority& priority() const { return priority_; }

 private:
  RateControllerSettings s_;
  int m_, n_;
  TaskStack stack_;
  TaskPriority priority_;
  JointLimitGuard guard_;
  RateCommand cmd_;
};

}  // namespace vmsim
