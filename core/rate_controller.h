// One control tick of resolved-rate motion control, independent of the simulator:
//   e = sigma_d - sigma, x_dot = sigma_d_dot + K e, zeta = J# x_dot, then velocity limits.
// Sized once (task dimension m, nzeta n); tick() does not allocate.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "core/jacobian_measures.h"
#include "core/resolved_rate.h"
#include "core/solver.h"
#include "core/target.h"
#include "core/task_space.h"

namespace vmsim {

struct RateControllerSettings {
  TaskSpace task = TaskSpace::Position;
  SolverMethod method = SolverMethod::Dls;
  SolverOptions solver;
  Eigen::VectorXd gain;         // size 1 (scalar) or m
  bool feedforward = true;
  bool open_loop = false;
  Eigen::VectorXd speed_limit;  // size 1 (scalar) or n; empty = none
};

struct RateCommand {
  Eigen::VectorXd zeta;       // n, after limits
  Eigen::VectorXd error;      // m, e = sigma_d - sigma
  double pos_err = 0;         // |position part of the 6-D error| [m]
  double ori_err = 0;         // |rotation vector of R_d R^T| [rad]
  double limit_scale = 1;     // factor applied by the velocity limits (1 = none)
  SolveStatus status = SolveStatus::Ok;
  JacobianMeasures measures;  // of the task Jacobian
};

class RateController {
 public:
  RateController(const RateControllerSettings& settings, int nzeta);
  // J: 6 x n twist Jacobian (world, linear first) at the end-effector.
  const RateCommand& tick(const Matrix6Xd& J, const Frame& ee, const TargetState& target);
  int taskDim() const { return m_; }

 private:
  RateControllerSettings s_;
  int m_, n_;
  ResolvedRateLaw law_;
  std::unique_ptr<VelocitySolver> solver_;
  Eigen::VectorXd limits_;
  Eigen::MatrixXd J_task_;
  Eigen::VectorXd sigma_dot_, x_dot_;
  SolveResult solve_;
  RateCommand cmd_;
};

}  // namespace vmsim
