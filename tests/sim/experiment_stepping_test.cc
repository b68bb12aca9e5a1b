// The experiment loop stepped tick by tick (Experiment, sim/experiment.h), as the Python
// binding's Simulation steps it: the caller's command applied as given, over one period.
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/experiment.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;

// 2-link planar arm, planar task, a static target, control period dt = 0.01 s.
Config steppingConfig(const std::vector<std::string>& sets = {}) {
  return inlineConfig(
      "model:\n  mjcf: ../mjcf/planar2.xml\n  q0: [0.3, 1.2]\n"
      "sim:\n  timestep: 0.002\n  control_every: 5\n  duration: 0.5\n"
      "task:\n  space: planar\n"
      "target:\n  path: static\n  point: [0.8, 1.0, 0]\n"
      "controller:\n  method: dls\n  damping: 0.1\n  gain: 2\n",
      sets);
}

struct SteppedTickRecorder : RunObserver {
  std::vector<Eigen::VectorXd> zeta;
  std::vector<double> err, limit_scale;
  void onTick(const Plant&, const TickRecord& r) override {
    zeta.push_back(*r.zeta);
    err.push_back(r.pos_err);
    limit_scale.push_back(r.limit_scale);
  }
};

TEST(ExperimentStepping, TheBuiltInCommandGivenBackIsTheRun) {
  SteppedTickRecorder whole, stepped;
  RunOptions o;
  o.observers = {&whole};
  const RunResult r = runExperiment(steppingConfig(), o);
  o.observers = {&stepped};
  Experiment e(steppingConfig(), o);
  while (!e.done()) e.advance(Eigen::VectorXd(e.builtinZeta()));
  const RunResult s = e.finish();
  ASSERT_EQ(whole.err.size(), 51u);
  ASSERT_EQ(stepped.err.size(), whole.err.size());
  for (size_t i = 0; i < whole.err.size(); ++i) {
    EXPECT_EQ(stepped.err[i], whole.err[i]) << i;
    EXPECT_EQ(stepped.zeta[i], whole.zeta[i]) << i;
  }
  EXPECT_EQ(s.status, RunStatus::Ok);
  EXPECT_EQ(s.metrics.rms_position_error, r.metrics.rms_position_error);
}

// Kinematic mode integrates the arm joints linearly: q(t + dt) = q(t) + zeta dt, whatever the
// speed limit (the caller's command bypasses the built-in law's limits).
TEST(ExperimentStepping, TheCallersCommandIsIntegratedAsGiven) {
  SteppedTickRecorder rec;
  RunOptions o;
  o.observers = {&rec};
  Experiment e(steppingConfig({"controller.speed_limit=0.1"}), o);
  const double dt = e.controlPeriod();
  ASSERT_DOUBLE_EQ(dt, 0.01);
  const Eigen::VectorXd q0 = e.armPositions();
  const Eigen::Vector2d zeta(1.0, -0.5);
  EXPECT_LT(e.command().limit_scale, 1.0) << "the built-in command is limited here";
  e.advance(zeta);
  EXPECT_EQ(e.tickIndex(), 1);
  EXPECT_DOUBLE_EQ(e.time(), dt);
  EXPECT_NEAR(e.armPositions()[0], q0[0] + 1.0 * dt, 1e-15);
  EXPECT_NEAR(e.armPositions()[1], q0[1] - 0.5 * dt, 1e-15);
  EXPECT_EQ(e.lastZeta(), Eigen::VectorXd(zeta));
  EXPECT_EQ(rec.limit_scale[0], 1.0);
  EXPECT_EQ(rec.zeta[0], Eigen::VectorXd(zeta));
}

TEST(ExperimentStepping, AWrongSizedCommandThrowsAndTheTickStays) {
  Experiment e(steppingConfig(), RunOptions{});
  EXPECT_THROW(e.advance(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_EQ(e.tickIndex(), 0);
  e.advance(Eigen::VectorXd::Zero(2));
  EXPECT_EQ(e.tickIndex(), 1);
}

TEST(ExperimentStepping, FinishingEarlyIsACancelledRunAtTheLastRecordedTick) {
  Experiment e(steppingConfig(), RunOptions{});
  for (int i = 0; i < 3; ++i) e.advance();
  const RunResult r = e.finish();
  EXPECT_EQ(r.status, RunStatus::Cancelled);
  EXPECT_EQ(r.metrics.ticks, 3);
  EXPECT_DOUBLE_EQ(r.sim_time, 0.02);
  EXPECT_THROW(e.finish(), std::logic_error);
}

TEST(ExperimentStepping, ANonFiniteCommandEndsTheRunAsDiverged) {
  Experiment e(steppingConfig(), RunOptions{});
  e.advance(Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0));
  ASSERT_TRUE(e.done());
  EXPECT_THROW(e.advance(), std::logic_error);
  EXPECT_EQ(e.finish().status, RunStatus::Diverged);
}

}  // namespace
}  // namespace vmsim
