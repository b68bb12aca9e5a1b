// The sweep's task, joint, vehicle and effort metrics: each results.csv cell recomputed
// independently from the run's log.csv (log_every 1: a row per control tick), the columns
// present only where they apply, rank_by over them, and rank_by's error naming the sweep's metrics.
#include "sweep/sweep_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/log/run_log.h"
#include "sweep/sweep.h"
#include "tests/sweep/sweep_test_support.h"

namespace vmsim {
namespace {

using testing::readText;
using testing::TempDir;
using testing::writeSweep;

bool hasColumn(const SweepTable& t, const std::string& name) { return t.column(name) >= 0; }

std::vector<std::string> prefixed(const CsvLog& log, const std::string& prefix) { return log.namesWithPrefix(prefix); }

double rmsOf(const std::vector<double>& v) {
  double sq = 0;
  for (double x : v) sq += x * x;
  return std::sqrt(sq / static_cast<double>(v.size()));
}

double peakOf(const CsvLog& log, const std::string& prefix) {
  double peak = 0;
  for (const std::string& c : prefixed(log, prefix)) {
    for (double x : log.column(c)) peak = std::max(peak, std::abs(x));
  }
  return peak;
}

// The vehicle's tilt from its logged roll and pitch: acos(cos roll cos pitch), the angle between
// its z axis and the world's (the metric computes it in a better conditioned form).
std::vector<double> tiltOf(const CsvLog& log) {
  std::vector<double> out;
  const std::vector<double>& roll = log.column("vehicle_roll");
  const std::vector<double>& pitch = log.column("vehicle_pitch");
  for (size_t k = 0; k < roll.size(); ++k) out.push_back(std::acos(std::cos(roll[k]) * std::cos(pitch[k])));
  return out;
}

void expectNear(const SweepTable& t, size_t row, const std::string& column, double expected, double tol = 1e-9) {
  ASSERT_TRUE(hasColumn(t, column)) << column;
  EXPECT_NEAR(t.number(row, column), expected, tol * std::max(1.0, std::abs(expected))) << column << " row " << row;
}

SweepOutcome runWithLogs(const SweepSpec& spec, const std::string& out) {
  SweepSettings s;
  s.out_dir = out;
  s.jobs = 2;
  s.write_logs = true;
  s.link_plot = false;
  return runSweep(spec, s);
}

// The 8-thruster ROV with its 4-joint arm in water (dynamic mode), stack joint_limits > ee >
// vehicle_attitude: every kind of metric but the wheels'.
const char* kRovStack =
    "set: {sim.duration: 0.3, output.log_every: 1}\n"
    "grid:\n"
    "  controller.gain: [1, 3]\n"
    "rank_by: min_joint_margin\n";

TEST(SweepMetrics, StackSweepCellsMatchEachRunsLog) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "rov.yaml", kRovStack, "rov8_task_priority.yaml"));
  const SweepOutcome out = runWithLogs(spec, dir / "out");
  const SweepTable t = readSweepCsv(dir / "out/results.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const char* c :
       {"task_joint_limits_rms_error", "task_joint_limits_final_error", "task_ee_rms_error", "task_ee_final_error",
        "task_vehicle_attitude_rms_error", "task_vehicle_attitude_final_error", "min_joint_margin",
        "rms_vehicle_attitude_rad", "final_vehicle_attitude_rad", "peak_joint_torque", "peak_thrust_N"})
    EXPECT_TRUE(hasColumn(t, c)) << c;
  // Not of this sweep: a position task, no wheels.
  EXPECT_FALSE(hasColumn(t, "final_orientation_error_rad"));
  EXPECT_FALSE(hasColumn(t, "peak_wheel_command_rad_s"));
  for (size_t r = 0; r < t.rows.size(); ++r) {
    ASSERT_EQ(t.text(r, "status"), "ok");
    const CsvLog log = readCsvLog(sweepRunDir(dir / "out/runs", t.rowIndex(r)) + "/log.csv");
    ASSERT_EQ(static_cast<double>(log.rows()), t.number(r, "control_ticks"));
    for (const std::string& err : prefixed(log, "err_")) {
      const std::vector<double>& e = log.column(err);
      expectNear(t, r, "task_" + err.substr(4) + "_rms_error", rmsOf(e));
      expectNear(t, r, "task_" + err.substr(4) + "_final_error", e.back());
    }
    const std::vector<double>& margin = log.column("joint_margin");
    expectNear(t, r, "min_joint_margin", *std::min_element(margin.begin(), margin.end()));
    const std::vector<double> tilt = tiltOf(log);
    expectNear(t, r, "rms_vehicle_attitude_rad", rmsOf(tilt), 1e-7);  // acos: ~1e-8 rad near level
    expectNear(t, r, "final_vehicle_attitude_rad", tilt.back(), 1e-7);
    EXPECT_GT(t.number(r, "final_vehicle_attitude_rad"), 0.0);
    expectNear(t, r, "peak_joint_torque", peakOf(log, "tau_"));
    expectNear(t, r, "peak_thrust_N", peakOf(log, "thrust_"));
    EXPECT_GT(t.number(r, "peak_thrust_N"), 0.0);
  }
  // The stack's errors are those summary.json reports.
  const std::string summary = readText(sweepRunDir(dir / "out/runs", 0) + "/summary.json");
  EXPECT_NE(summary.find("\"joint_limits\""), std::string::npos);
  // report.md: a second table of them, ranked by min_joint_margin, higher first.
  const std::string report = readText(dir / "out/report.md");
  EXPECT_NE(report.find("## Task, joint, vehicle and effort metrics"), std::string::npos) << report;
  EXPECT_NE(report.find("Ranked by `min_joint_margin` (higher is better)"), std::string::npos) << report;
  const size_t best = t.number(0, "min_joint_margin") >= t.number(1, "min_joint_margin") ? 0 : 1;
  EXPECT_EQ(rankRows(out.table, "min_joint_margin").front(), best);
}

TEST(SweepMetrics, RankByARunMetricOrdersTheRowsByIt) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "rank.yaml",
                                                  "set: {sim.duration: 0.5}\n"
                                                  "grid:\n"
                                                  "  controller.gain: [0.5, 4, 1.5]\n"
                                                  "rank_by: task_vehicle_attitude_final_error\n",
                                                  "uvms_task_priority.yaml"));
  const SweepOutcome out = runSweep(spec, SweepSettings{});
  const std::vector<size_t> order = rankRows(out.table, spec.rank_by);
  ASSERT_EQ(order.size(), 3u);
  for (size_t i = 1; i < order.size(); ++i)
    EXPECT_LE(out.table.number(order[i - 1], spec.rank_by), out.table.number(order[i], spec.rank_by));
  // The values differ between the gains, so the order is the metric's, not the index order.
  EXPECT_NE(out.table.number(0, spec.rank_by), out.table.number(1, spec.rank_by));
}

TEST(SweepMetrics, ColumnsThatDoNotApplyAreAbsent) {
  TempDir dir;
  // Planar arm, one task, kinematic, no vehicle: only the fixed metrics.
  const SweepSpec planar =
      loadSweepFile(writeSweep(dir, "p.yaml", "set: {sim.duration: 0.2}\ngrid:\n  controller.gain: [1, 2]\n"));
  EXPECT_EQ(runSweep(planar, SweepSettings{}).table.columns, sweepColumns(planar.varied_keys));
  // Wheeled base in dynamic mode: the joint and wheel peaks, no attitude (the ground holds it level).
  const SweepSpec wheeled = loadSweepFile(
      writeSweep(dir, "w.yaml", "set: {sim.duration: 0.2, output.log_every: 1}\ngrid:\n  controller.gain: [1, 2]\n",
                 "wheeled_dynamic.yaml"));
  runWithLogs(wheeled, dir / "w");
  const SweepTable t = readSweepCsv(dir / "w/results.csv");
  EXPECT_FALSE(hasColumn(t, "rms_vehicle_attitude_rad"));
  EXPECT_FALSE(hasColumn(t, "peak_thrust_N"));
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const CsvLog log = readCsvLog(sweepRunDir(dir / "w/runs", t.rowIndex(r)) + "/log.csv");
    expectNear(t, r, "peak_wheel_command_rad_s", peakOf(log, "wheel_cmd_"));
    expectNear(t, r, "peak_joint_torque", peakOf(log, "tau_"));
  }
}

TEST(SweepMetrics, StacksThatDifferShareTheUnitedColumnsWithEmptyCells) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(writeSweep(dir, "s.yaml",
                                                  "set: {sim.duration: 0.2}\n"
                                                  "runs:\n"
                                                  "  - {label: one, set: {tasks: [{type: ee}]}}\n"
                                                  "  - {label: two, set: {tasks: [{type: ee}, {type: posture}]}}\n",
                                                  "uvms_task_priority.yaml"));
  const SweepTable t = runSweep(spec, SweepSettings{}).table;
  ASSERT_TRUE(hasColumn(t, "task_posture_rms_error"));
  EXPECT_EQ(t.text(0, "task_posture_rms_error"), "");  // a one-task stack has no levels
  EXPECT_GT(t.number(1, "task_posture_rms_error"), 0.0);
  EXPECT_TRUE(hasColumn(t, "rms_vehicle_attitude_rad"));
  EXPECT_NE(t.text(0, "rms_vehicle_attitude_rad"), "");
}

TEST(SweepMetrics, AnUnknownRankByNamesItsPlaceAndThisSweepsMetrics) {
  TempDir dir;
  const SweepSpec spec = loadSweepFile(
      writeSweep(dir, "k.yaml", "set: {sim.duration: 0.2}\nrank_by: task_ee_rms_eror\n", "rov8_task_priority.yaml"));
  try {
    runSweep(spec, SweepSettings{});
    FAIL() << "rank_by task_ee_rms_eror accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("k.yaml:3:10: key 'rank_by': 'task_ee_rms_eror' is not a metric of this sweep"), std::string::npos)
        << m;
    EXPECT_NE(m.find("did you mean 'task_ee_rms_error'"), std::string::npos) << m;
    EXPECT_NE(m.find("rms_position_error_m, "), std::string::npos) << m;
    EXPECT_NE(m.find("task_vehicle_attitude_final_error, min_joint_margin, rms_vehicle_attitude_rad"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("peak_thrust_N"), std::string::npos) << m;
    EXPECT_EQ(m.find("peak_wheel_command_rad_s"), std::string::npos) << m;  // not of this sweep
  }
}

TEST(SweepMetrics, NamesOfALogsColumns) {
  const std::vector<std::string> cols = {
      "t",      "ori_err",   "err_ee",     "err_posture", "joint_margin", "vehicle_roll", "vehicle_pitch",
      "tau_a1", "thrust_f1", "wheel_cmd_l"};
  EXPECT_EQ(runMetricNames(cols, true, true),
            (std::vector<std::string>{"final_orientation_error_rad", "task_ee_rms_error", "task_ee_final_error",
                                      "task_posture_rms_error", "task_posture_final_error", "min_joint_margin",
                                      "rms_vehicle_attitude_rad", "final_vehicle_attitude_rad", "peak_joint_torque",
                                      "peak_thrust_N", "peak_wheel_command_rad_s"}));
  EXPECT_EQ(runMetricNames({"t", "ori_err", "err_ee"}, false, false), std::vector<std::string>{});
  std::vector<std::string> all = {"task_ee_rms_error", "peak_joint_torque"};
  uniteMetricNames(&all, {"final_orientation_error_rad", "task_obstacle_rms_error", "min_joint_margin"});
  EXPECT_EQ(all, (std::vector<std::string>{"final_orientation_error_rad", "task_ee_rms_error",
                                           "task_obstacle_rms_error", "min_joint_margin", "peak_joint_torque"}));
  EXPECT_FALSE(sweepMetricLowerIsBetter("min_joint_margin"));
  EXPECT_TRUE(sweepMetricLowerIsBetter("peak_thrust_N"));
  EXPECT_FALSE(sweepMetricLowerIsBetter("min_sigma_min"));
}

}  // namespace
}  // namespace vmsim
