// The experiment loop (sim/experiment.cc) with task stacks, against the theory: a compatible
// secondary task converges at its own gain (the UVMS hull levels as (1 - K dt)^k while the arm
// tracks), and the range guarantee in dynamic mode: on random targets, reachable or not, the
// reference never leaves the ranges, MuJoCo's joint-limit constraint never becomes active and
// the logged joints stay within 1e-3 rad of their ranges.
#include <cmath>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "core/kinematics/vehicle_pose.h"
#include "sim/controller_setup.h"
#include "sim/experiment.h"
#include "sim/log/run_log.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::shippedConfig;

struct HullRecorder : RunObserver {
  std::vector<double> roll, pitch, err;
  void onTick(const Plant& plant, const TickRecord& r) override {
    const Vector6d eta = plant.vehicle()->pose(plant.data());
    roll.push_back(eta[3]);
    pitch.push_back(eta[4]);
    err.push_back(r.pos_err);
  }
};

TEST(ExperimentTasks, UvmsHullLevelsAsOneMinusKdtToTheKWhileTheArmTracks) {
  for (double dt : {0.01, 0.005}) {
    // control period dt = 5 physics steps; no speed limit, so no tick is scaled
    const Config c =
        shippedConfig("uvms_task_priority.yaml",
                      {"sim.duration=4", "sim.control_every=5",
                       std::string("sim.timestep=") + (dt == 0.01 ? "0.002" : "0.001"), "controller.speed_limit=1e9"});
    HullRecorder rec;
    RunOptions o;
    o.observers = {&rec};
    const RunResult r = runExperiment(c, o);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
    const double K = 1.0;
    double worst = 0;
    for (size_t k = 0; k < rec.roll.size(); ++k) {
      const double predicted = 0.2 * std::pow(1.0 - K * dt, static_cast<double>(k));
      worst = std::max({worst, std::abs(rec.roll[k] - predicted), std::abs(rec.pitch[k] - predicted)});
    }
    std::printf(
        "[ figures ] dt = %g s: max |attitude - 0.2 (1 - K dt)^k| = %.3g rad over %zu ticks; final ee error %.3g m\n",
        dt, worst, rec.roll.size(), rec.err.back());
    EXPECT_LT(worst, 0.02 * 0.2) << "dt = " << dt;
    EXPECT_LT(rec.err.back(), 0.01);  // the arm tracks the circle meanwhile
  }
}

// Records the worst excursion beyond the ranges and whether MuJoCo's limit constraint fired.
struct RangeRecorder : RunObserver {
  JointRanges ranges;
  double worst_logged = -1e9, worst_reference = -1e9;
  int limit_constraint_ticks = 0, guard_ticks = 0;
  double dt = 0;
  void onStart(const Plant& plant, const Config& c) override {
    ranges = plant.armRanges();
    dt = c.sim.timestep * c.sim.control_every;
  }
  void onTick(const Plant& plant, const TickRecord& r) override {
    const Eigen::VectorXd q = plant.armPositions();
    const Eigen::VectorXd ref = q + r.zeta->tail(q.size()) * dt;
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      worst_logged = std::max({worst_logged, ranges.lo[j] - q[j], q[j] - ranges.hi[j]});
      worst_reference = std::max({worst_reference, ranges.lo[j] - ref[j], ref[j] - ranges.hi[j]});
    }
    guard_ticks += r.range_guard_acted ? 1 : 0;
    const mjData* d = plant.data();
    for (int i = 0; i < d->nefc; ++i) {
      if (d->efc_type[i] == mjCNSTR_LIMIT_JOINT) {
        ++limit_constraint_ticks;
        break;
      }
    }
  }
};

// Starts and targets from which the minimum-norm motion runs into range ends (found by a
// search over random start/goal pairs, see docs/task_priority.md), reachable and not; each with
// the default stack (avoidance) and with the guarantee alone, which drives joints to their ends.
TEST(ExperimentTasks, DynamicModeKeepsTheSevenDofArmInsideItsRangesOnTargetsThatPushIntoThem) {
  const char* cases[][2] = {
      {"[-1.6130, 0.6856, 0.8459, 0.1498, -1.3264, 1.5937, 1.4554]", "[-0.740, 0.007, 0.841]"},
      {"[-1.7997, -0.5606, 1.0515, 0.7077, 2.0719, -0.2610, 1.6129]", "[-0.158, -0.656, 0.314]"},
      {"[-2.1856, -1.6403, 2.2910, -0.6851, 0.4584, -0.1681, -0.9125]", "[-0.422, 0.041, -0.038]"},
      {"[-1.6130, 0.6856, 0.8459, 0.1498, -1.3264, 1.5937, 1.4554]", "[-1.5, 0.0, 0.9]"},  // out of reach
      {"[2.6, 0.7, 0, -1.4, 0, 0.7, 0]", "[-0.9, -0.5, 0.3]"},                             // behind, out of reach
  };
  double worst_logged = -1, worst_reference = -1;
  int constraint_ticks = 0, guard_ticks = 0;
  for (const auto& c : cases) {
    for (const char* stack : {"", "tasks:\n  - {type: ee}\n"}) {
      std::ostringstream yaml;
      yaml << "model:\n  mjcf: ../mjcf/arm7.xml\n  q0: " << c[0] << "\n"
           << "sim:\n  mode: dynamic\n  duration: 5\n"
           << "target:\n  path: static\n  point: " << c[1] << "\n"
           << stack;
      RangeRecorder rec;
      RunOptions o;
      o.observers = {&rec};
      const RunResult res = runExperiment(inlineConfig(yaml.str()), o);
      ASSERT_EQ(res.status, RunStatus::Ok) << res.reason;
      worst_logged = std::max(worst_logged, rec.worst_logged);
      worst_reference = std::max(worst_reference, rec.worst_reference);
      constraint_ticks += rec.limit_constraint_ticks;
      guard_ticks += rec.guard_ticks;
    }
  }
  std::printf(
      "[ figures ] dynamic arm7, %zu cases x 2 stacks: worst logged excursion %.3g rad, reference %.3g rad, "
      "limit-constraint ticks %d, guarantee acted on %d ticks\n",
      std::size(cases), worst_logged, worst_reference, constraint_ticks, guard_ticks);
  EXPECT_GT(worst_logged, -2e-3);    // the joints do reach their range ends ...
  EXPECT_LE(worst_reference, 1e-9);  // ... the reference never leaves them ...
  EXPECT_LE(worst_logged, 1e-3);     // ... nor do the joints, beyond 1e-3 rad
  EXPECT_EQ(constraint_ticks, 0);
}

// The set-based task's activation is the inequality itself, so at a switch the active row asks
// what the free command gives and the command is continuous: on a static target each joint's
// row switches on and off a bounded number of times, not once per tick (no chatter). The log
// columns are read back: err_<task> per task, activation_joint_limits (the largest row activation, 0..1),
// range_guard.
TEST(ExperimentTasks, JointLimitsActiveSetDoesNotChatterAndTheLogHasTheTaskColumns) {
  const Config c = shippedConfig("arm7_joint_limits.yaml");
  const std::string dir = ::testing::TempDir() + "/vmsim_joint_limits_chatter";
  RunOptions o;
  o.out_dir = dir;
  const RunResult r = runExperiment(c, o);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  const CsvLog log = readCsvLog(dir + "/log.csv");
  const std::vector<double>& active = log.column("activation_joint_limits");
  const std::vector<double>& err_ee = log.column("err_ee");
  const std::vector<double>& pos_err = log.column("pos_err");
  const std::vector<double>& guard = log.column("range_guard");
  const std::vector<double>& margin = log.column("joint_margin");
  int switches = 0;
  double guard_ticks = 0, min_margin = 1e9;
  for (size_t k = 0; k < log.rows(); ++k) {
    if (k > 0 && (active[k] > 0) != (active[k - 1] > 0)) ++switches;
    EXPECT_GE(active[k], 0.0);
    EXPECT_LE(active[k], 1.0);
    EXPECT_DOUBLE_EQ(err_ee[k], pos_err[k]);  // the ee task's error norm is the position error
    guard_ticks += guard[k];
    min_margin = std::min(min_margin, margin[k]);
  }
  std::printf("[ figures ] arm7_joint_limits: the joint_limits active set changes %d times in %zu ticks\n", switches,
              log.rows());
  EXPECT_GT(switches, 0);      // the task does act in this run ...
  EXPECT_LE(switches, 2 * 7);  // ... each of the 7 rows at most on once and off once, never per tick
  EXPECT_EQ(static_cast<long>(guard_ticks), r.joint_limit_ticks);
  EXPECT_DOUBLE_EQ(min_margin, r.min_joint_margin);
  EXPECT_GT(min_margin, 0.0);  // inside every range all the run
}

TEST(ExperimentTasks, APostureOfTheWrongLengthNamesTheFileLineAndKey) {
  const Config c =
      inlineConfig("model:\n  mjcf: ../mjcf/arm7.xml\ntasks:\n  - {type: ee}\n  - {type: posture, q: [0, 0, 0]}\n");
  const Plant plant(c);
  try {
    makeRateController(c, plant);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inline.yaml:5"), std::string::npos) << m;
    EXPECT_NE(m.find("tasks[1].q"), std::string::npos) << m;
    EXPECT_NE(m.find("3 values given for 7"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace vmsim
