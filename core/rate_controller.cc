#include "core/rate_controller.h"

#include <stdexcept>
#include <string>

#include "core/rotation.h"
#include "core/velocity_limits.h"

namespace vmsim {
namespace {

Eigen::VectorXd expand(const Eigen::VectorXd& v, int size, const char* what) {
  if (v.size() == 1) return Eigen::VectorXd::Constant(size, v[0]);
  if (v.size() != size) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(v.size()) + " values given, expected 1 or " +
                                std::to_string(size));
  }
  return v;
}

}  // namespace

RateController::RateController(const RateControllerSettings& s, int nzeta)
    : s_(s), m_(taskDimension(s.task)), n_(nzeta) {
  law_.gain = expand(s.gain, m_, "controller.gain");
  law_.feedforward = s.feedforward;
  law_.open_loop = s.open_loop;
  if (s.speed_limit.size() != 0) limits_ = expand(s.speed_limit, n_, "controller.speed_limit");
  if (s.method == SolverMethod::Wdls && s.solver.weights.size() != 0 && s.solver.weights.size() != n_) {
    throw std::invalid_argument("controller.weights: " + std::to_string(s.solver.weights.size()) +
                                " weights given for " + std::to_string(n_) + " DOFs");
  }
  solver_ = makeSolver(s.method, s.solver);
  J_task_.resize(m_, n_);
  cmd_.zeta.setZero(n_);
  cmd_.error.setZero(m_);
}

const RateCommand& RateController::tick(const Matrix6Xd& J, const Frame& ee, const TargetState& target) {
  Frame desired;
  desired.p = target.p;
  desired.R = target.R;
  taskError(s_.task, desired, ee, &cmd_.error);
  cmd_.pos_err = s_.task == TaskSpace::Planar ? cmd_.error.norm() : (target.p - ee.p).norm();
  cmd_.ori_err = s_.task == TaskSpace::Pose ? cmd_.error.tail<3>().norm() : 0.0;
  taskVelocity(s_.task, target.v, target.w, &sigma_dot_);
  taskJacobian(s_.task, J, &J_task_);
  // x_dot = sigma_d_dot + K e ; zeta = J# x_dot
  law_.commandedTaskVelocity(sigma_dot_, cmd_.error, &x_dot_);
  solver_->solve(J_task_, x_dot_, &solve_);
  cmd_.zeta = solve_.zeta;
  cmd_.status = solve_.status;
  cmd_.measures = measureJacobian(solve_.singular_values);
  cmd_.limit_scale = scaleToVelocityLimits(limits_, &cmd_.zeta);
  return cmd_;
}

}  // namespace vmsim
