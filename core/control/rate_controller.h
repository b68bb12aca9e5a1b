// One control tick of resolved-rate motion control, independent of the simulator, as a stack
// of tasks in priority order (core/tasks/, docs/task_priority.md):
//   each task: e_i, J_i, x_i = sigma_i,d_dot + K_i e_i -> the priority scheme
//   (core/control/task_priority.h) -> zeta -> velocity limits -> the joint-range guarantee.
// The default stack is the ee task alone: zeta = J# (sigma_d_dot + K e), the seeds' law
// (lecture 2), computed as the one-level case of the scheme; with limited joints and
// controller.joint_limits on, the set-based joint_limits task sits above it.
// Sized once (nzeta n), every row count of a set-based task included: tick() does not
// allocate (tests/no_alloc).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "core/solvers/jacobian_measures.h"
#include "core/control/joint_limit_guard.h"
#include "core/control/joint_ranges.h"
#include "core/solvers/singular_values.h"
#include "core/solvers/solver.h"
#include "core/control/target.h"
#include "core/config/task_config.h"
#include "core/control/task_priority.h"
#include "core/kinematics/task_space.h"
#include "core/tasks/task_stack.h"

namespace vmsim {

struct RateControllerSettings {
  TaskSpace task = TaskSpace::Position;
  SolverMethod method = SolverMethod::Dls;
  SolverOptions solver;
  Eigen::VectorXd gain;         // ee task: size 1 (scalar) or m
  bool feedforward = true;
  bool open_loop = false;
  Eigen::VectorXd speed_limit;  // size 1 (scalar) or n; empty = none
  std::vector<TaskSpec> tasks;  // the stack, highest first; empty = the default stack
  PriorityScheme priority = PriorityScheme::Recursive;
  TaskModel model;              // nnu, floating, q0, joint types (nzeta is the constructor's)
  JointRanges ranges;           // of the arm joints; empty = all unlimited
  bool joint_limits = true;     // the hard range guarantee (and the default joint_limits task)
  double braking_time = 0;      // [s] guarantee horizon beyond the control period (dynamic mode)
  double range_band = 0;        // [rad | m] the guarantee keeps the reference this far inside (dynamic mode)
};

struct RateCommand {
  Eigen::VectorXd zeta;       // n, after limits
  Eigen::VectorXd error;      // m, e = sigma_d - sigma of the ee task
  double pos_err = 0;         // |position part of the 6-D error| [m]
  double ori_err = 0;         // |rotation vector of R_d R^T| [rad]
  double limit_scale = 1;     // factor applied by the velocity limits (1 = none)
  bool range_guard_acted = false;  // the joint-range guarantee reduced the command
  SolveStatus status = SolveStatus::Ok;  // of the ee task's level
};

class RateController {
 public:
  RateController(const RateControllerSettings& settings, int nzeta);
  // in: J (6 x n twist Jacobian, world, linear first, at the ee), ee frame, target, arm
  // positions, vehicle orientation; dt: the control period [s] the command is held for.
  const RateCommand& tick(const TaskInputs& in, double dt);
  int taskDim() const { return m_; }

  // The measures of the last tick's ee task Jacobian (sigma_min, manipulability, condition):
  // computed on the first call after a tick (from the singular values its solver found, or
  // from the Jacobian), so only the ticks that log them pay for them.
  const JacobianMeasures& measures();
  // Where measures() takes them from this tick, for another thread to compute them the same
  // way (log.csv's writer): the ee level's own singular values (values), else the ee task
  // Jacobian (jacobian, m x n); measuresOf() computes them.
  struct MeasuresSource {
    const Eigen::VectorXd* values = nullptr;
    const Eigen::MatrixXd* jacobian = nullptr;
  };
  MeasuresSource measuresSource() const;
  // Whether that Jacobian's sigma_min is certainly >= s, without the measures where a Cholesky
  // test decides it (SingularValues::certainlyAtLeast); where it returns false, measures()
  // tells. For a run's smallest sigma_min: only ticks that may lower it compute it.
  bool sigmaMinCertainlyAtLeast(double s);

  // The stack, for logs: names, error norms, active rows of set-based tasks.
  const std::vector<Task*>& tasks() const { return stack_.tasks; }
  bool guaranteeOn() const { return guard_.active() && s_.joint_limits; }
  const JointRanges& ranges() const { return s_.ranges; }
  const TaskPriority& priority() const { return priority_; }

 private:
  RateControllerSettings s_;
  int m_, n_;
  TaskStack stack_;
  TaskPriority priority_;
  JointLimitGuard guard_;
  Eigen::VectorXd limits_;
  SingularValues ee_singular_values_;  // of the ee Jacobian where its level's solver has none for it
  Eigen::VectorXd ee_values_;  // their values
  RateCommand cmd_;
  JacobianMeasures measures_;  // of the last tick, once measures() computed them
  bool measured_ = false;
  // The ee level's own singular values, where they are those of the ee Jacobian; else null.
  const Eigen::VectorXd* eeLevelValues() const;
};

// The measures from a RateController::MeasuresSource's values, or from the Jacobian J (m x n)
// by `sv` (its buffers reused): the same numbers as RateController::measures().
JacobianMeasures measuresOf(const Eigen::VectorXd* values, const Eigen::MatrixXd& J, SingularValues* sv,
                            Eigen::VectorXd* scratch);

// The stack a settings object describes: its tasks, or the default (the ee task, with the
// joint_limits task above it when joint_limits is on and a controlled joint has a range).
std::vector<TaskSpec> effectiveTaskList(const RateControllerSettings& s);

}  // namespace vmsim
