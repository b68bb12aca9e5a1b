// The inputs MuJoCo integrates in each physics step of a dynamic-mode run, recorded so that
// the same steps can be replayed with bare mj_step (vmsim bench: the physics speed limit of a
// run is bare mj_step over the run's own states and inputs, not over an arm at rest, which
// MuJoCo steps ~25% faster). Per step: ctrl (nu), qfrc_applied (nv), xfrc_applied
// (6 x nbody), mocap_pos (3 x nmocap), mocap_quat (4 x nmocap), as they stand just before
// mj_step2. A locked vehicle's pinning (Plant::holdVehicle) is not an input and is not
// replayed.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

namespace vmsim {

class StepInputRecorder {
 public:
  // Appends the inputs of the step about to be integrated.
  void record(const mjModel* m, const mjData* d);
  long steps() const;
  // Writes the inputs of recorded step `step` into d (the replay's step `step`).
  void apply(const mjModel* m, mjData* d, long step) const;

 private:
  static size_t stride(const mjModel* m);
  std::vector<mjtNum> values_;
  size_t stride_ = 0;
};

}  // namespace vmsim
