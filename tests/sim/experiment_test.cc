// The experiment loop against the seeds' theory of resolved-rate control.
#include "sim/experiment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/solvers/jacobian_measures.h"
#include "sim/log/run_log.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::shippedConfig;

// Records every tick's error vector norm and command.
struct Recorder : RunObserver {
  std::vector<double> t, err, peak;
  std::vector<Eigen::VectorXd> zeta;
  void onTick(const Plant&, const TickRecord& r) override {
    t.push_back(r.t);
    err.push_back(r.pos_err);
    zeta.push_back(*r.zeta);
    peak.push_back(r.zeta->cwiseAbs().maxCoeff());
  }
};

Recorder runRecorded(const Config& c, RunResult* result = nullptr) {
  Recorder rec;
  RunOptions o;
  o.observers = {&rec};
  const RunResult r = runExperiment(c, o);
  if (result) *result = r;
  return rec;
}

// 2-link planar arm (a1 = 1, a2 = 0.75), planar task, control period dt = 0.01 s.
const char* kPlanar =
    "model:\n  mjcf: ../mjcf/planar2.xml\n  q0: [0.2, 1.4]\n"
    "sim:\n  timestep: 0.002\n  control_every: 5\n"
    "task:\n  space: planar\n"
    "controller:\n  method: pinv\n";

// Seeds 2.2: with J J# = I the error obeys e' = -K e; the discrete loop with exact
// integration gives e_{k+1} = (1 - K dt) e_k + O(dt^2) for a moving target.
TEST(Experiment, KinematicErrorDecaysAsOneMinusKdtPerTick) {
  const double K = 5.0, dt = 0.01;
  const Recorder rec = runRecorded(inlineConfig(
      std::string(kPlanar) + "  gain: 5\n  feedforward: true\n"
                             "target:\n  path: circle\n  point: [0.9, 0.6, 0]\n  radius: 0.3\n  period: 6\n",
      {"sim.duration=1.0"}));
  ASSERT_GT(rec.err[0], 0.2);
  // The O(dt^2) remainder per tick (curvature of the kinematics and of the path) is
  // ~1e-4 m here, so |e_k| - (1 - K dt)^k |e_0| stays within a few mm while the error
  // falls by more than 100x over 1 s.
  double worst = 0;
  for (size_t k = 0; k < rec.err.size(); ++k) {
    const double predicted = std::pow(1.0 - K * dt, static_cast<double>(k)) * rec.err[0];
    worst = std::max(worst, std::abs(rec.err[k] - predicted));
  }
  EXPECT_LT(worst, 0.004) << "largest deviation from (1 - K dt)^k e_0";
  // The one-step ratio itself while the error is large: (1 - K dt) = 0.95.
  for (size_t k = 0; k < 20; ++k) EXPECT_NEAR(rec.err[k + 1] / rec.err[k], 1.0 - K * dt, 0.01) << "tick " << k;
}

// Feedforward off, target on a line with velocity v: e_{k+1} = (1 - K dt) e_k + v dt has the
// fixed point e* = v / K, whatever dt: the steady-state lag is |v| / K.
TEST(Experiment, WithoutFeedforwardSteadyStateErrorIsSpeedOverGain) {
  for (double K : {2.0, 5.0}) {
    const double speed = 0.05;
    RunResult r;
    const Recorder rec =
        runRecorded(inlineConfig(std::string(kPlanar) + "  gain: " + std::to_string(K) + "\n  feedforward: false\n" +
                                     "target:\n  path: line\n  point: [1.2, -0.2, 0]\n  velocity: [0, 0.05, 0]\n",
                                 {"sim.duration=6", "model.q0=[-0.2, 0.9]"}),
                    &r);
    // After 6 s the transient exp(-K t) is below 1e-5 of the initial offset; the remaining
    // deviation from v / K comes from the arm's changing Jacobian (< 1%).
    EXPECT_NEAR(rec.err.back(), speed / K, 0.01 * speed / K) << "K = " << K;
    // With feedforward on the lag vanishes.
    const Recorder ff =
        runRecorded(inlineConfig(std::string(kPlanar) + "  gain: " + std::to_string(K) + "\n  feedforward: true\n" +
                                     "target:\n  path: line\n  point: [1.2, -0.2, 0]\n  velocity: [0, 0.05, 0]\n",
                                 {"sim.duration=6", "model.q0=[-0.2, 0.9]"}));
    EXPECT_LT(ff.err.back(), 1e-4);
  }
}

// Seeds 2.2: open-loop integration q(k+1) = q(k) + J^-1 x_dot dt drifts; closed loop does not.
TEST(Experiment, OpenLoopDriftsAwayAndClosedLoopDoesNot) {
  const Recorder open = runRecorded(shippedConfig("open_loop_drift.yaml"));
  const Recorder closed =
      runRecorded(shippedConfig("open_loop_drift.yaml", {"controller.open_loop=false", "controller.gain=2"}));
  ASSERT_LT(open.err.front(), 1e-12);  // starts on the target
  const size_t n = open.err.size();
  EXPECT_GT(open.err[n / 2], 0.005);
  EXPECT_GT(open.err[n - 1], 2 * open.err[n / 4]);  // still growing
  EXPECT_GT(open.err[n - 1], 0.02);
  // Closed loop: bounded by the per-tick O(dt^2) remainder / (K dt) (coarse 20 Hz control).
  EXPECT_LT(*std::max_element(closed.err.begin(), closed.err.end()), 0.01);
  EXPECT_LT(closed.err.back(), open.err.back() / 4);
}

// Target outside the workspace (r = 2.236 m > a1 + a2 = 1.75 m): the arm stretches into
// the boundary singularity theta2 = 0.
TEST(Experiment, DlsStaysBoundedAtSingularityAndStopsAtTheNearestReachablePoint) {
  RunResult r;
  const Recorder rec = runRecorded(shippedConfig("planar_dls_outside.yaml", {"controller.speed_limit=1e9"}), &r);
  EXPECT_EQ(r.status, RunStatus::Ok);
  const double lambda = 0.1, K = 2.0;
  // |zeta| <= |x_dot| / (2 lambda) with |x_dot| <= K |e|.
  for (size_t k = 0; k < rec.zeta.size(); ++k) {
    ASSERT_TRUE(rec.zeta[k].allFinite());
    EXPECT_LE(rec.zeta[k].norm(), K * rec.err[k] / (2 * lambda) + 1e-9) << "tick " << k;
  }
  // The closest point of the workspace to the target lies on the outer circle.
  EXPECT_NEAR(rec.err.back(), std::hypot(2.0, 1.0) - 1.75, 2e-3);
  EXPECT_GT(r.metrics.degraded_ticks, 0);
}

TEST(Experiment, InverseAndPinvReportTheSingularityInsteadOfNaN) {
  for (const char* method : {"inverse", "pinv"}) {
    RunResult r;
    const Recorder rec =
        runRecorded(shippedConfig("planar_inverse_outside.yaml", {std::string("controller.method=") + method}), &r);
    EXPECT_EQ(r.status, RunStatus::Ok) << method;
    EXPECT_GT(r.metrics.degraded_ticks, 0) << method;
    EXPECT_LT(r.metrics.min_sigma_min, 1e-3) << method;
    for (const auto& z : rec.zeta) ASSERT_TRUE(z.allFinite()) << method;
  }
}

// Jacobian transpose on a static target: V = |e|^2 / 2 has V' = -e^T J J^T K e <= 0, so the
// error never grows and converges to a reachable target.
// summary.json's min_sigma_min is the minimum over every tick, computed off the control thread:
// against the minimum of every tick's measures computed here, for a DH arm (dls), a planar arm
// driven into its singularity (degraded ticks), a projected ee level (task priority) and pinv;
// and with log_every 7. Each run with log.csv written and without it (the measures are then
// computed on the writer's thread alone).
TEST(Experiment, SmallestSigmaMinIsTheMinimumOverEveryTick) {
  struct Measures : RunObserver {
    JacobianMeasurer measurer;
    double min = std::numeric_limits<double>::infinity();
    long ticks = 0;
    void onTick(const Plant&, const TickRecord& r) override {
      min = std::min(min, measurer.of(r.controller->eeJacobian()).sigma_min);
      ++ticks;
    }
  };
  const std::vector<Config> configs = {shippedConfig("default.yaml", {"sim.duration=3"}),
                                       shippedConfig("planar_dls_outside.yaml"),
                                       shippedConfig("uvms_task_priority.yaml", {"sim.duration=2"}),
                                       shippedConfig("planar_inverse_outside.yaml", {"controller.method=pinv"}),
                                       shippedConfig("default.yaml", {"sim.duration=3", "output.log_every=7"})};
  const std::string dir = ::testing::TempDir() + "/vmsim_sigma_min";
  for (const Config& c : configs) {
    for (bool logged : {false, true}) {
      Measures every;
      RunOptions o;
      o.observers = {&every};
      if (logged) o.out_dir = dir;
      const RunResult r = runExperiment(c, o);
      const std::string what = c.source + (logged ? " (log.csv)" : "");
      EXPECT_GT(every.ticks, 100) << what;
      EXPECT_EQ(r.metrics.min_sigma_min, every.min) << what;
      EXPECT_GT(r.metrics.min_sigma_min, 0) << what;
      if (logged) {  // the log's own column read back (shortest round-trip text): every tick, or every 7th
        const CsvLog log = readCsvLog(dir + "/log.csv");
        const std::vector<double>& col = log.column("sigma_min");
        const double logged_min = *std::min_element(col.begin(), col.end());
        if (c.log_every == 1)
          EXPECT_EQ(logged_min, every.min) << what;
        else
          EXPECT_GE(logged_min, every.min) << what;
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Experiment, TransposeConvergesToAReachableStaticTarget) {
  RunResult r;
  const Recorder rec = runRecorded(shippedConfig("planar_transpose_inside.yaml", {"sim.duration=15"}), &r);
  for (size_t k = 1; k < rec.err.size(); ++k) EXPECT_LE(rec.err[k], rec.err[k - 1] + 1e-12) << "tick " << k;
  EXPECT_LT(rec.err.back(), 1e-4);
}

// Dynamic mode (mj_step with gravity, PI velocity loop with bias compensation): the default
// experiment is tracked with rms error < 2 cm and, after the initial 1.5 s transient,
// with error < 5 mm.
TEST(Experiment, DynamicModeTracksTheDefaultExperimentWithBoundedError) {
  RunResult r;
  const Recorder rec = runRecorded(shippedConfig("default.yaml", {"sim.mode=dynamic"}), &r);
  EXPECT_EQ(r.status, RunStatus::Ok);
  EXPECT_EQ(r.physics_steps, 5000);
  EXPECT_LT(r.metrics.rms_position_error, 0.02);
  for (size_t k = 0; k < rec.t.size(); ++k) {
    if (rec.t[k] > 1.5) {
      EXPECT_LT(rec.err[k], 0.005) << "t = " << rec.t[k];
    }
  }
  // And it is really the physics: without gravity compensation the error is larger.
  RunResult no_comp;
  runRecorded(shippedConfig("default.yaml", {"sim.mode=dynamic", "low_level.gravity_compensation=false"}), &no_comp);
  EXPECT_GT(no_comp.metrics.rms_position_error, r.metrics.rms_position_error);
}

TEST(Experiment, SpeedLimitsScaleTheWholeCommand) {
  RunResult r;
  const Recorder rec = runRecorded(shippedConfig("tracking_k10.yaml", {"controller.speed_limit=0.5"}), &r);
  EXPECT_GT(r.metrics.saturated_ticks, 0);
  for (double p : rec.peak) EXPECT_LE(p, 0.5 + 1e-12);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Experiment, LogIsDeterministicAndHasOneRowPerTick) {
  const std::string dir = ::testing::TempDir() + "/vmsim_determinism";
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir + "/a";
  const Config c = shippedConfig("default.yaml", {"sim.duration=2", "sim.mode=dynamic"});
  runExperiment(c, o);
  o.out_dir = dir + "/b";
  runExperiment(c, o);
  const std::string a = readFile(dir + "/a/log.csv");
  EXPECT_EQ(a, readFile(dir + "/b/log.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 201);  // header + ticks 0..200
  EXPECT_EQ(
      a.substr(0, a.find('\n')),
      "t,target_x,target_y,target_z,target_qw,target_qx,target_qy,target_qz,ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz,"
      "pos_err,ori_err,q_shoulder_pan,q_shoulder_lift,q_elbow,q_wrist_roll,q_wrist_pitch,q_wrist_yaw,"
      "qdot_shoulder_pan,qdot_shoulder_lift,qdot_elbow,qdot_wrist_roll,qdot_wrist_pitch,qdot_wrist_yaw,"
      "tau_shoulder_pan,tau_shoulder_lift,tau_elbow,tau_wrist_roll,tau_wrist_pitch,tau_wrist_yaw,"
      "zeta_shoulder_pan,zeta_shoulder_lift,zeta_elbow,zeta_wrist_roll,"
      "zeta_wrist_pitch,zeta_wrist_yaw,sigma_min,manipulability,condition,limit_scale");
  // summary.json lists the same columns, with units.
  const nlohmann::json sj = nlohmann::json::parse(readFile(dir + "/a/summary.json"));
  std::string names;
  for (const auto& col : sj["columns"]) names += (names.empty() ? "" : ",") + col["name"].get<std::string>();
  EXPECT_EQ(names, a.substr(0, a.find('\n')));
  EXPECT_EQ(sj["columns"][0]["unit"], "s");
  EXPECT_EQ(sj["columns"][29]["name"], "tau_shoulder_pan");
  EXPECT_EQ(sj["columns"][29]["unit"], "N m");
  const std::string summary = readFile(dir + "/a/summary.json");
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(summary.find("\"rms_position_error_m\""), std::string::npos);
  // No temporary files are left behind.
  for (const auto& f : std::filesystem::directory_iterator(dir + "/a"))
    EXPECT_EQ(f.path().string().find(".tmp"), std::string::npos);
}

TEST(Experiment, DivergenceIsAResultNotACrash) {
  RunResult r;
  runRecorded(shippedConfig("planar_dls_outside.yaml", {"sim.divergence_error=0.3"}), &r);
  EXPECT_EQ(r.status, RunStatus::Diverged);
  EXPECT_NE(r.reason.find("exceeded sim.divergence_error"), std::string::npos) << r.reason;
}

// A time step far too large for the UVMS in water: MuJoCo's instability check fires and resets
// the state; the run stops there as diverged (it does not go on from qpos0 as if nothing
// happened), saying what to change.
TEST(Experiment, MujocoInstabilityStopsTheRunAsDiverged) {
  RunResult r;
  runRecorded(shippedConfig("uvms_dynamic.yaml", {"sim.timestep=0.05", "sim.duration=5"}), &r);
  EXPECT_EQ(r.status, RunStatus::Diverged);
  EXPECT_NE(r.reason.find("MuJoCo reported an unstable simulation"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("sim.timestep"), std::string::npos) << r.reason;
  EXPECT_LT(r.sim_time, 5.0);
}

TEST(Experiment, CancelStopsAtTheNextTick) {
  std::atomic<bool> cancel{true};
  RunOptions o;
  o.cancel = &cancel;
  const RunResult r = runExperiment(shippedConfig("default.yaml"), o);
  EXPECT_EQ(r.status, RunStatus::Cancelled);
  EXPECT_EQ(r.metrics.ticks, 1);
}

// Provenance: summary.json names the versions and the overrides, and config.effective.yaml
// beside it repeats the run: its log is byte-identical (dynamic vehicle run: wheels, contacts).
TEST(Experiment, EffectiveConfigReproducesTheLogByteForByte) {
  const std::string dir = ::testing::TempDir() + "/vmsim_effective";
  std::filesystem::remove_all(dir);
  for (const char* name : {"wheeled_dynamic.yaml", "planar_dls_outside.yaml"}) {
    RunOptions o;
    o.out_dir = dir + "/a";
    const Config c = shippedConfig(name, {"sim.duration=0.6", "controller.gain=3.5"});
    runExperiment(c, o);
    const Config again = loadConfigFile(dir + "/a/config.effective.yaml");
    EXPECT_TRUE(again.overrides.empty());
    o.out_dir = dir + "/b";
    runExperiment(again, o);
    const std::string a = readFile(dir + "/a/log.csv");
    EXPECT_GT(a.size(), 100u);
    EXPECT_EQ(a, readFile(dir + "/b/log.csv")) << name;
    const std::string summary = readFile(dir + "/a/summary.json");
    EXPECT_NE(summary.find("\"overrides\": [\n    \"sim.duration=0.6\",\n    \"controller.gain=3.5\"\n  ]"),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("\"mujoco_version\": \"2.2.2\""), std::string::npos) << summary;  // mj_version() 222
    EXPECT_NE(summary.find("\"vmsim_version\": \"0.1.0"), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"effective_config\": \"config.effective.yaml\""), std::string::npos) << summary;
    std::filesystem::remove_all(dir);
  }
}

}  // namespace
}  // namespace vmsim
