// The recorded inputs of a dynamic run replayed by bare mj_step reproduce the run: the same
// physics steps (vmsim bench's baseline is only fair if this holds).
#include "sim/step_input_recorder.h"

#include <gtest/gtest.h>

#include "sim/experiment.h"
#include "sim/plant.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::shippedConfig;

class FinalQpos : public RunObserver {
 public:
  void onFinish(const Plant& p, const RunResult&) override {
    qpos.assign(p.data()->qpos, p.data()->qpos + p.model()->nq);
  }
  std::vector<mjtNum> qpos;
};

// Torque loop (arm6), the model's own actuators through ctrl (panda), thrusters and buoyancy
// through xfrc_applied on a free joint (uvms), wheels (wheeled).
TEST(StepInputRecorder, ReplayingTheRecordedInputsReproducesTheRun) {
  for (const char* name : {"arm6_dynamic.yaml", "panda_dynamic.yaml", "uvms_dynamic.yaml", "wheeled_dynamic.yaml"}) {
    const Config c = shippedConfig(name, {"sim.duration=1"});
    StepInputRecorder inputs;
    FinalQpos end;
    RunOptions o;
    o.step_inputs = &inputs;
    o.observers = {&end};
    const RunResult r = runExperiment(c, o);
    ASSERT_EQ(r.status, RunStatus::Ok) << name;
    ASSERT_GT(r.physics_steps, 0) << name;
    ASSERT_EQ(inputs.steps(), r.physics_steps) << name;
    Plant plant(c);
    const mjModel* m = plant.model();
    mjData* d = plant.data();
    for (long s = 0; s < inputs.steps(); ++s) {
      inputs.apply(m, d, s);
      mj_step(m, d);
    }
    double moved = 0;
    Plant start(c);
    for (int i = 0; i < m->nq; ++i) {
      EXPECT_NEAR(d->qpos[i], end.qpos[static_cast<size_t>(i)], 1e-12) << name << " qpos " << i;
      moved = std::max(moved, std::abs(end.qpos[static_cast<size_t>(i)] - start.data()->qpos[i]));
    }
    EXPECT_GT(moved, 1e-3) << name << ": the run must move for the replay to mean anything";
  }
}

}  // namespace
}  // namespace vmsim
