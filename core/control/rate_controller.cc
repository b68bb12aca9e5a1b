#include "core/control/rate_controller.h"

#include <stdexcept>
#include <string>

#include "core/control/velocity_limits.h"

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

EeTaskSettings eeSettings(const RateControllerSettings& s) {
  EeTaskSettings e;
  e.space = s.task;
  e.gain = s.gain;
  e.feedforward = s.feedforward;
  e.open_loop = s.open_loop;
  return e;
}

TaskModel taskModel(const RateControllerSettings& s, int nzeta) {
  TaskModel m = s.model;
  m.nzeta = nzeta;
  const int narm = nzeta - m.nnu;
  if (m.q0.size() != narm) m.q0 = Eigen::VectorXd::Zero(narm);
  if (static_cast<int>(m.revolute.size()) != narm) m.revolute.assign(static_cast<size_t>(narm), true);
  return m;
}

JointRanges rangesFor(const RateControllerSettings& s, int nzeta) {
  const int narm = nzeta - s.model.nnu;
  return s.ranges.size() == narm ? s.ranges : JointRanges::unlimited(narm);
}

}  // namespace

std::vector<TaskSpec> effectiveTaskList(const RateControllerSettings& s) {
  if (!s.tasks.empty()) return s.tasks;
  return defaultTaskList(s.joint_limits && s.ranges.anyLimited());
}

RateController::RateController(const RateControllerSettings& s, int nzeta)
    : s_(s), m_(taskDimension(s.task)), n_(nzeta),
      stack_(makeTaskStack(effectiveTaskList(s), taskModel(s, nzeta), rangesFor(s, nzeta), eeSettings(s))),
      priority_(s.priority, s.method, s.solver, nzeta, static_cast<int>(stack_.tasks.size())),
      guard_(rangesFor(s, nzeta), s.model.nnu, s.braking_time, s.range_band) {
  s_.ranges = rangesFor(s, nzeta);
  if (s.speed_limit.size() != 0) limits_ = expand(s.speed_limit, n_, "controller.speed_limit");
  if (s.method == SolverMethod::Wdls && s.solver.weights.size() != 0 && s.solver.weights.size() != n_) {
    throw std::invalid_argument("controller.weights: " + std::to_string(s.solver.weights.size()) +
                                " weights given for " + std::to_string(n_) + " DOFs");
  }
  cmd_.zeta.setZero(n_);
  cmd_.error.setZero(m_);
  priority_.reserve(stack_.tasks);  // every active-set size preallocated: tick() does not allocate
  // measures() and sigmaMinCertainlyAtLeast() may work on the ee Jacobian: size them now
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(m_, n_);
  ee_singular_values_.certainlyAtLeast(zero, 1.0);
  ee_singular_values_.compute(zero, &ee_values_);
}

const RateCommand& RateController::tick(const TaskInputs& in, double dt) {
  for (Task* t : stack_.tasks) t->update(in);
  // the priority scheme: zeta from the stack (one level: zeta = J# x)
  priority_.solve(stack_.tasks, &cmd_.zeta);
  const EeTask& ee = *stack_.ee;
  cmd_.error = ee.error();
  cmd_.pos_err = ee.positionError();
  cmd_.ori_err = ee.orientationError();
  cmd_.status = priority_.levelResult(stack_.ee_level).status;
  measured_ = false;
  cmd_.limit_scale = scaleToVelocityLimits(limits_, &cmd_.zeta);
  cmd_.range_guard_acted = s_.joint_limits && guard_.active() && guard_.apply(*in.q_arm, dt, &cmd_.zeta);
  return cmd_;
}

const Eigen::VectorXd* RateController::eeLevelValues() const {
  const int lvl = stack_.ee_level;
  // a recursive scheme solves a projected ee level on J N, not on J
  if (priority_.levelProjected(lvl) && s_.priority == PriorityScheme::Recursive) return nullptr;
  const SolveResult& r = priority_.levelResult(lvl);
  return r.has_singular_values ? &r.singular_values : nullptr;
}

JacobianMeasures measuresOf(const Eigen::VectorXd* values, const Eigen::MatrixXd& J, SingularValues* sv,
                            Eigen::VectorXd* scratch) {
  if (values) return measureJacobian(*values);
  sv->compute(J, scratch);
  return measureJacobian(*scratch);
}

RateController::MeasuresSource RateController::measuresSource() const {
  MeasuresSource m;
  m.values = eeLevelValues();
  m.jacobian = &stack_.ee->jacobian();
  return m;
}

const JacobianMeasures& RateController::measures() {
  if (measured_) return measures_;
  measures_ = measuresOf(eeLevelValues(), stack_.ee->jacobian(), &ee_singular_values_, &ee_values_);
  measured_ = true;
  return measures_;
}

bool RateController::sigmaMinCertainlyAtLeast(double s) {
  if (measured_) return measures_.sigma_min >= s;
  if (const Eigen::VectorXd* values = eeLevelValues()) return measureJacobian(*values).sigma_min >= s;
  return ee_singular_values_.certainlyAtLeast(stack_.ee->jacobian(), s);
}

}  // namespace vmsim
