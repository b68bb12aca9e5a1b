// The metrics a sweep records per run (results.csv columns, rank_by choices).
//   Every sweep: the fixed metrics of sweepMetrics(), read from a run's RunResult.
//   Where they apply (runMetricNames): the stack's, the vehicle's and the effort metrics,
//   computed during the run by RunMetricsObserver from the same per-tick values that go to
//   log.csv (its columns by name, sim/log/run_log.h), over every control tick:
//     final_orientation_error_rad       pose ee task: ori_err at the last tick [rad]
//     task_<name>_rms_error, _final_error  a stack of more than one level: err_<name> (the
//                                       task's error norm, its own units: m, rad or mixed)
//     min_joint_margin                  the range guarantee is on: smallest joint_margin [rad | m]
//     rms_vehicle_attitude_rad,         a floating base that is not locked: its tilt, the angle
//     final_vehicle_attitude_rad        between its z axis and the world's (from vehicle_roll,
//                                       vehicle_pitch) [rad]
//     peak_joint_torque                 dynamic mode: largest |tau_<joint>| [N m, N for a slide joint]
//     peak_thrust_N                     dynamic mode, thrusters: largest |thrust_<thruster>| [N]
//     peak_wheel_command_rad_s          dynamic mode, wheels: largest |wheel_cmd_<wheel>| [rad/s]
// A sweep's columns are the union over its runs (sweepRunMetricNames in sweep.h), in the order
// above; a run without one of them (a stack without that task) has an empty cell.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/experiment.h"

namespace vmsim {

struct SweepMetric {
  const char* name;  // column name, unit suffixed: "rms_position_error_m"
  const char* description;
  bool lower_is_better;  // ranking direction
};

// The metrics in results.csv column order.
const std::vector<SweepMetric>& sweepMetrics();
// Index into sweepMetrics(), or -1.
int findSweepMetric(const std::string& name);
// "rms_position_error_m, max_position_error_m, ..." for error messages.
std::string sweepMetricNames();

// The values of sweepMetrics() for one run, in the same order.
std::vector<double> sweepMetricValues(const RunResult& r);

// The ranking direction of any metric name: the fixed table's, higher for min_joint_margin,
// lower for the others.
bool sweepMetricLowerIsBetter(const std::string& name);

// The metrics beyond sweepMetrics() that apply to a run with these log.csv columns (order of
// the header comment). pose: the ee task is a pose task; floating_moves: a floating base that
// is not locked.
std::vector<std::string> runMetricNames(const std::vector<std::string>& log_columns, bool pose, bool floating_moves);

// Whether `name` is of the form of a runMetricNames() metric.
bool isRunMetricName(const std::string& name);

// Appends the names of `more` not yet in `all` (the union in first-seen order, by kind: the
// orientation, the tasks, the margin, the vehicle, the efforts).
void uniteMetricNames(std::vector<std::string>* all, const std::vector<std::string>& more);

// Computes runMetricNames()'s values during a run: attach it to RunOptions::observers.
class RunMetricsObserver : public RunObserver {
 public:
  void onStart(const Plant& plant, const Config& config) override;
  void onTick(const Plant& plant, const TickRecord& tick) override;
  // Name -> value of the run's metrics (empty before the first tick). The tasks' errors and
  // the smallest joint margin are the run's own (RunResult::tasks, min_joint_margin); the
  // rest is accumulated here, tick by tick.
  std::map<std::string, double> values(const RunResult& result) const;
  // Their names, in runMetricNames() order (empty before the first tick).
  const std::vector<std::string>& names() const { return names_; }

 private:
  enum class Kind { FinalOrientation, Task, Margin, Attitude, PeakTorque, PeakThrust, PeakWheel };
  struct Source {
    Kind kind;
    std::string name;                  // task name for Kind::Task
    std::vector<std::size_t> columns;  // empty for Kind::Task and Kind::Margin (from the RunResult)
  };
  void prepare(const Plant& plant, const TickRecord& tick);
  bool pose_ = false, floating_moves_ = false, prepared_ = false;
  std::vector<LogColumns> blocks_;  // those holding a needed column
  std::vector<double> row_;         // their values at a tick
  std::vector<Source> sources_;
  std::vector<std::string> names_;
  std::vector<double> sum_sq_, last_, extreme_;  // per source
  long ticks_ = 0;
};

}  // namespace vmsim
