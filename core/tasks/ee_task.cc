#include "core/tasks/ee_task.h"

namespace vmsim {

EeTask::EeTask(const EeTaskSettings& s, int nzeta)
    : Task("ee", taskDimension(s.space), nzeta, s.gain), space_(s.space) {
  law_.feedforward = s.feedforward;
  law_.open_loop = s.open_loop;
}

void EeTask::update(const TaskInputs& in) {
  Frame desired;
  desired.p = in.target.p;
  desired.R = in.target.R;
  taskError(space_, desired, in.ee, &error_);
  pos_err_ = space_ == TaskSpace::Planar ? error_.norm() : (in.target.p - in.ee.p).norm();
  ori_err_ = space_ == TaskSpace::Pose ? error_.tail<3>().norm() : 0.0;
  taskVelocity(space_, in.target.v, in.target.w, &feedforward_);
  taskJacobian(space_, *in.ee_jacobian, &jacobian_);
}

}  // namespace vmsim
