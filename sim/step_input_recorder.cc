#include "sim/step_input_recorder.h"

#include <algorithm>

namespace vmsim {
namespace {

// The recorded arrays in record order, each as (pointer into d, size).
template <typename Data, typename F>
void forEachField(const mjModel* m, Data* d, F f) {
  f(d->ctrl, static_cast<size_t>(m->nu));
  f(d->qfrc_applied, static_cast<size_t>(m->nv));
  f(d->xfrc_applied, static_cast<size_t>(6 * m->nbody));
  f(d->mocap_pos, static_cast<size_t>(3 * m->nmocap));
  f(d->mocap_quat, static_cast<size_t>(4 * m->nmocap));
}

}  // namespace

size_t StepInputRecorder::stride(const mjModel* m) {
  return static_cast<size_t>(m->nu + m->nv + 6 * m->nbody + 7 * m->nmocap);
}

void StepInputRecorder::record(const mjModel* m, const mjData* d) {
  if (stride_ == 0) stride_ = stride(m);
  forEachField(m, d, [this](const mjtNum* p, size_t n) { values_.insert(values_.end(), p, p + n); });
}

long StepInputRecorder::steps() const { return stride_ ? static_cast<long>(values_.size() / stride_) : 0; }

void StepInputRecorder::apply(const mjModel* m, mjData* d, long step) const {
  const mjtNum* src = values_.data() + static_cast<size_t>(step) * stride_;
  forEachField(m, d, [&src](mjtNum* p, size_t n) {
    std::copy(src, src + n, p);
    src += n;
  });
}

}  // namespace vmsim
