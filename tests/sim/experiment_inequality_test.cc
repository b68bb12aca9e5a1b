// Closed-loop behaviour of the set-based tasks with smooth activation (core/tasks/activation.h,
// core/control/task_priority.cc) against `activation: switch`, and of variable damping:
// the active set does not chatter, the command has no jump at activation, entering a joint's
// margin costs the ee little, and the locked UVMS stretched towards a far target settles.
// Each figure is printed; each test also runs the behaviour it guards against.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim/experiment.h"
#include "sim/log/run_log.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::shippedConfig;

CsvLog runLog(const Config& c, const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/vmsim_inequality_" + name;
  RunOptions o;
  o.out_dir = dir;
  const RunResult r = runExperiment(c, o);
  EXPECT_EQ(r.status, RunStatus::Ok) << r.reason;
  return readCsvLog(dir + "/log.csv");
}

// How often the task's active set (activation > 0) changes over the run.
int activeSetChanges(const CsvLog& log, const std::string& task) {
  const std::vector<double>& a = log.column("activation_" + task);
  int changes = 0;
  for (size_t k = 1; k < a.size(); ++k) changes += (a[k] > 0) != (a[k - 1] > 0) ? 1 : 0;
  return changes;
}

// max_i |zeta_i(k) - zeta_i(k-1)| at tick k (k >= 1), over the logged zeta_ columns.
std::vector<double> commandJumps(const CsvLog& log) {
  std::vector<double> jumps(log.rows(), 0.0);
  for (const std::string& name : log.namesWithPrefix("zeta_")) {
    const std::vector<double>& z = log.column(name);
    for (size_t k = 1; k < z.size(); ++k) jumps[k] = std::max(jumps[k], std::abs(z[k] - z[k - 1]));
  }
  return jumps;
}

std::string jointLimitsStack(const std::string& activation) {
  return "tasks=[{type: joint_limits, activation: " + activation + "}, {type: ee}]";
}

// arm7_joint_limits in dynamic mode: with smooth activation the joint_limits task's active
// set changes as often as in kinematic mode (3 times: on, off, on); the switch toggles rows for
// single ticks (13 changes). The arm around the pillar (joint_limits and obstacle tasks above
// the ee task) enters the obstacle's zone once per approach in both modes.
TEST(ExperimentInequality, SmoothActivationDoesNotChatterInEitherMode) {
  int changes[2][2];  // [smooth, switch][kinematic, dynamic]
  for (int s = 0; s < 2; ++s) {
    for (int d = 0; d < 2; ++d) {
      const Config c = shippedConfig("arm7_joint_limits.yaml", {jointLimitsStack(s == 0 ? "smooth" : "switch"),
                                                                d == 0 ? "sim.mode=kinematic" : "sim.mode=dynamic"});
      changes[s][d] = activeSetChanges(runLog(c, "chatter"), "joint_limits");
    }
  }
  std::printf("[ figures ] arm7_joint_limits active-set changes, kinematic / dynamic: smooth %d / %d, switch %d / %d\n",
              changes[0][0], changes[0][1], changes[1][0], changes[1][1]);
  EXPECT_LE(changes[0][0], 4);
  EXPECT_LE(changes[0][1], 4);
  EXPECT_GT(changes[1][1], 6);  // the switch chatters in dynamic mode
  for (const char* mode : {"sim.mode=kinematic", "sim.mode=dynamic"}) {
    const CsvLog log = runLog(shippedConfig("arm7_obstacle.yaml", {mode}), "obstacle_chatter");
    std::printf("[ figures ] arm7_obstacle %s: active-set changes joint_limits %d, obstacle %d\n", mode,
                activeSetChanges(log, "joint_limits"), activeSetChanges(log, "obstacle"));
    EXPECT_LE(activeSetChanges(log, "joint_limits"), 2) << mode;
    EXPECT_GE(activeSetChanges(log, "obstacle"), 1) << mode;  // the task does act
    EXPECT_LE(activeSetChanges(log, "obstacle"), 2) << mode;
  }
}

// At every tick where a joint_limits row enters or leaves the stack, the command changes no
// more than the ee task alone changes it at that tick (x 1.25 + 1e-3 rad/s): the activation
// adds no jump of its own. With the switch the command jumps there (0.46 against 0.15 rad/s).
TEST(ExperimentInequality, TheCommandHasNoJumpWhereARowEntersTheStack) {
  const CsvLog free_run = runLog(shippedConfig("arm7_joint_limits.yaml", {"tasks=[{type: ee}]"}), "free");
  const std::vector<double> free_jumps = commandJumps(free_run);
  double worst[2] = {0, 0};  // the largest jump / free jump at a change, smooth and switch
  for (int s = 0; s < 2; ++s) {
    const CsvLog log =
        runLog(shippedConfig("arm7_joint_limits.yaml", {jointLimitsStack(s == 0 ? "smooth" : "switch")}), "jump");
    const std::vector<double> jumps = commandJumps(log);
    const std::vector<double>& a = log.column("activation_joint_limits");
    for (size_t k = 1; k < a.size(); ++k) {
      if ((a[k] > 0) == (a[k - 1] > 0)) continue;
      for (size_t i = k; i <= std::min(k + 1, a.size() - 1); ++i) {  // the tick and the next
        worst[s] = std::max(worst[s], (jumps[i] - 1e-3) / free_jumps[i]);
      }
    }
  }
  std::printf(
      "[ figures ] arm7_joint_limits: the largest command jump at a change of the active set, over the ee "
      "task alone's: smooth %.3f, switch %.3f\n",
      worst[0], worst[1]);
  EXPECT_LE(worst[0], 1.25);
  EXPECT_GT(worst[1], 1.25);
}

// A 7-DOF arm tracking a circle (10 cm/s class, K = 10) that takes joint a4 into its 0.1 rad
// margin (to 0.013 rad from its range end with the ee task alone): with smooth activation the
// largest tracking error after the first second is within 1.5x of the ee task alone's; the
// switch costs more.
TEST(ExperimentInequality, EnteringAJointMarginCostsTheEndEffectorLittle) {
  const std::string yaml =
      "model:\n  mjcf: ../mjcf/arm7.xml\n  site: ee\n  q0: [0, 0.4, 0, -1.9, 0, 0.6, 0]\nsim:\n  mode: kinematic\n"
      "  duration: 8\ntask:\n  space: position\ntarget:\n  path: circle\n  point: [0.40, 0, 0.40]\n  radius: 0.15\n"
      "  normal: [1, 0, 0]\n  period: 4\ncontroller:\n  method: dls\n  gain: 10\n";
  const auto maxErrorAfter1s = [&](const std::string& tasks, double* min_margin) {
    const CsvLog log = runLog(inlineConfig(yaml, {tasks}), "accuracy");
    double worst = 0;
    *min_margin = 1e9;
    for (size_t k = 0; k < log.rows(); ++k) {
      if (log.column("t")[k] >= 1.0) worst = std::max(worst, log.column("pos_err")[k]);
      *min_margin = std::min(*min_margin, log.column("joint_margin")[k]);
    }
    return worst;
  };
  double margin_single, margin_smooth, margin_switch;
  const double single = maxErrorAfter1s("tasks=[{type: ee}]", &margin_single);
  const double smooth = maxErrorAfter1s(jointLimitsStack("smooth"), &margin_smooth);
  const double hard = maxErrorAfter1s(jointLimitsStack("switch"), &margin_switch);
  std::printf(
      "[ figures ] max ee error after 1 s: ee alone %.3f mm (margin %.4f rad), smooth %.3f mm (%.4f), switch "
      "%.3f mm (%.4f)\n",
      1e3 * single, margin_single, 1e3 * smooth, margin_smooth, 1e3 * hard, margin_switch);
  EXPECT_LT(margin_single, 0.1);  // the circle does take a joint into its margin
  EXPECT_LE(smooth, 1.5 * single);
  EXPECT_GT(hard, smooth);
}

// The locked UVMS stretched towards a target 1.87 m out of reach (docs/vehicles.md): fixed
// damping 0.05 settles into a period-2 cycle (|zeta| about 22 rad/s every tick); variable
// damping (damping 0.3 below sigma_min 0.3, the exact pseudo-inverse above) settles: max
// |zeta| over the last 2 s < 0.1 rad/s, the arm stretched at the reach limit.
TEST(ExperimentInequality, VariableDampingSettlesTheLockedUvmsAtTheReachBoundary) {
  const std::vector<std::string> far = {"target.path=static",    "target.point=[3.239,0,-0.308]",
                                        "controller.method=dls", "controller.speed_limit=1e9",
                                        "sim.duration=10",       "sim.mode=kinematic",
                                        "vehicle.lock=true"};
  const auto lastTwoSeconds = [&](const std::vector<std::string>& damping, double* final_error) {
    std::vector<std::string> sets = far;
    sets.insert(sets.end(), damping.begin(), damping.end());
    const CsvLog log = runLog(shippedConfig("uvms_kinematic.yaml", sets), "locked");
    double worst = 0;
    for (const std::string& name : log.namesWithPrefix("zeta_")) {
      for (size_t k = 0; k < log.rows(); ++k)
        if (log.column("t")[k] >= 8.0) worst = std::max(worst, std::abs(log.column(name)[k]));
    }
    *final_error = log.column("pos_err").back();
    return worst;
  };
  double fixed_error, variable_error;
  const double fixed = lastTwoSeconds({"controller.damping=0.05"}, &fixed_error);
  const double variable = lastTwoSeconds({"controller.damping=0.3", "controller.damping_region=0.3"}, &variable_error);
  std::printf(
      "[ figures ] locked UVMS far target, max |zeta| over the last 2 s: fixed damping %.3f rad/s (final %.4f "
      "m), variable %.2e rad/s (final %.4f m)\n",
      fixed, fixed_error, variable, variable_error);
  EXPECT_GT(fixed, 1.0);  // the cycle of fixed damping
  EXPECT_LT(variable, 0.1);
  EXPECT_LE(variable_error, fixed_error + 1e-3);  // no further from the target
}

}  // namespace
}  // namespace vmsim
