#include "core/control/rate_controller.h"

#include "core/control/velocity_limits.h"
#include "core/expects.h"

namespace vmsim {
namespace {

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
  VMSIM_EXPECTS(m.q0.size() == m.narm() && static_cast<int>(m.revolute.size()) == m.narm(),
                "q0 and joint types of every arm joint");
  return m;
}

}  // namespace

RateController::RateController(const RateControllerSettings& s, int nzeta)
    : s_(s),
      m_(taskDimension(s.task)),
      n_(nzeta),
      stack_(makeTaskStack(s.tasks, taskModel(s, nzeta), s.ranges, eeSettings(s))),
      priority_(s.priority, s.method, s.solver, nzeta, static_cast<int>(stack_.tasks.size())),
      guard_(s.ranges, s.model.nnu, s.braking_time, s.range_band) {
  VMSIM_EXPECTS(s.ranges.size() == nzeta - s.model.nnu, "one range per arm joint");
  VMSIM_EXPECTS(s.speed_limit.size() == 0 || s.speed_limit.size() == n_, "a speed limit per DOF of zeta");
  cmd_.zeta.setZero(n_);
  cmd_.error.setZero(m_);
  priority_.reserve(stack_.tasks);  // every active-set size preallocated: tick() does not allocate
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
  cmd_.limit_scale = scaleToVelocityLimits(s_.speed_limit, &cmd_.zeta);
  cmd_.range_guard_acted = guaranteeOn() && guard_.apply(*in.q_arm, dt, &cmd_.zeta);
  return cmd_;
}

}  // namespace vmsim
