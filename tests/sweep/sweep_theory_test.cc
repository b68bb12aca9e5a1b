// The seeds' tracking theory, checked through sweeps (lecture 2, 4.3).
//
// Feedforward: zeta = J^-1 (sigma_d_dot + K e) gives e_dot = -K e, so the error from the initial
// offset decays as e^(-K t) and the rms error falls as K rises.
//
// No feedforward, target on a line at constant velocity v, kinematic mode (zeta applied exactly
// over each control period dt): with J zeta = K e_k the end-effector moves K e_k dt per period
// (to first order in dt; exact for the linearised map) while the target moves v dt, so
//     e_{k+1} = e_k - K dt e_k + v dt = (1 - K dt) e_k + v dt.
// Its fixed point e* satisfies e* = (1 - K dt) e* + v dt, i.e. K dt e* = v dt: e* = v / K exactly,
// for any dt with |1 - K dt| < 1 (0 < K dt < 2); the discrete loop does not change the steady
// state, only the transient, which decays as (1 - K dt)^k (continuous time: e^(-K t)). Starting at
// e_0 = 0: |e_k| = (|v| / K) (1 - (1 - K dt)^k). The remaining deviation comes from the arm's
// curvature (J changes within a period, O(dt^2)); it is asserted below 0.5 %.
#include <cmath>

#include <gtest/gtest.h>

#include "sweep/sweep.h"
#include "tests/sweep/sweep_test_support.h"

namespace vmsim {
namespace {

using testing::TempDir;
using testing::writeSweep;

TEST(SweepTheory, WithFeedforwardTheRmsErrorFallsAsTheGainRises) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "ff.yaml",
                                                  "set: {sim.duration: 4, controller.feedforward: true}\n"
                                                  "grid: {controller.gain: [0.5, 1, 2, 5, 10, 20]}\n"));
  SweepSettings s;
  s.jobs = 2;
  const SweepOutcome out = runSweep(spec, s);
  ASSERT_EQ(out.table.rows.size(), 6u);
  for (size_t r = 0; r < 6; ++r) ASSERT_EQ(out.table.text(r, "status"), "ok");
  for (size_t r = 1; r < 6; ++r) {
    EXPECT_LT(out.table.number(r, "rms_position_error_m"), 0.9 * out.table.number(r - 1, "rms_position_error_m"))
        << "K = " << out.table.text(r, "controller.gain");
  }
  // The best (rank 1) is the highest gain.
  EXPECT_EQ(rankRows(out.table, "rms_position_error_m").front(), 5u);
}

TEST(SweepTheory, WithoutFeedforwardTheSteadyStateErrorIsSpeedOverGain) {
  TempDir dir;
  // Planar arm at q0 = (0, pi/2): end-effector at (1.0, 0.75) m. The target starts there and
  // moves at v = (-0.04, 0.03) m/s, |v| = 0.05 m/s, staying well inside the workspace.
  const double v = 0.05, dt = 0.01, duration = 8.0;
  const SweepSpec spec =
      loadSweepFile(writeSweep(dir, "line.yaml",
                               "set:\n"
                               "  model.q0: [0, 1.5707963267948966]\n"
                               "  target: {path: line, point: [1.0, 0.75, 0], velocity: [-0.04, 0.03, 0]}\n"
                               "  controller: {method: inverse, feedforward: false}\n"
                               "  sim: {mode: kinematic, duration: 8, timestep: 0.002, control_every: 5}\n"
                               "grid: {controller.gain: [1, 2, 5, 10]}\n"));
  SweepSettings s;
  s.jobs = 2;
  const SweepOutcome out = runSweep(spec, s);
  ASSERT_EQ(out.table.rows.size(), 4u);
  for (size_t r = 0; r < 4; ++r) {
    ASSERT_EQ(out.table.text(r, "status"), "ok");
    const double K = out.table.number(r, "controller.gain");
    const long k = std::lround(duration / dt);
    const double predicted = v / K * (1.0 - std::pow(1.0 - K * dt, static_cast<double>(k)));
    const double final_error = out.table.number(r, "final_position_error_m");
    EXPECT_NEAR(final_error, v / K, 0.005 * v / K) << "K = " << K;          // |v| / K within 0.5 %
    EXPECT_NEAR(final_error, predicted, 0.005 * predicted) << "K = " << K;  // and the discrete transient
  }
}

TEST(SweepTheory, WithFeedforwardALineIsTrackedWithoutSteadyStateError) {
  TempDir dir;
  const SweepSpec spec =
      loadSweepFile(writeSweep(dir, "line_ff.yaml",
                               "set:\n"
                               "  model.q0: [0, 1.5707963267948966]\n"
                               "  target: {path: line, point: [1.0, 0.75, 0], velocity: [-0.04, 0.03, 0]}\n"
                               "  controller: {method: inverse, feedforward: true}\n"
                               "  sim.duration: 4\n"
                               "grid: {controller.gain: [2, 10]}\n"));
  SweepSettings s;
  const SweepOutcome out = runSweep(spec, s);
  for (size_t r = 0; r < out.table.rows.size(); ++r) {
    EXPECT_LT(out.table.number(r, "final_position_error_m"), 1e-4) << out.table.text(r, "label");
  }
}

}  // namespace
}  // namespace vmsim
