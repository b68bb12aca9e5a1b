#include "sweep/sweep_metrics.h"

#include <algorithm>
#include <cmath>

#include "sim/log/run_log.h"

namespace vmsim {

const std::vector<SweepMetric>& sweepMetrics() {
  static const std::vector<SweepMetric> kMetrics = {
      {"rms_position_error_m", "RMS of |p_d - p| over all control ticks [m]", true},
      {"max_position_error_m", "largest |p_d - p| [m]", true},
      {"final_position_error_m", "|p_d - p| at the last tick (the steady-state error) [m]", true},
      {"rms_orientation_error_rad", "RMS orientation error (pose task) [rad]", true},
      {"settle_time_s",
       "first control tick from which on |p_d - p| stays below metrics.settle_threshold [s]; 0 = below it from the "
       "first tick on; empty = never settled (report.md: not settled)",
       true},
      {"peak_speed", "largest |zeta_i| over DOFs and ticks [rad/s or m/s]", true},
      {"min_sigma_min", "smallest singular value of J seen (distance to singularity)", false},
      {"saturated_ticks", "ticks where the speed limit scaled the command", true},
      {"degraded_ticks", "ticks where the solver reported degraded or failed", true},
      {"control_ticks", "control ticks run", false},
      {"sim_time_s", "simulated time reached [s]", false},
  };
  return kMetrics;
}

int findSweepMetric(const std::string& name) {
  const auto& m = sweepMetrics();
  for (size_t i = 0; i < m.size(); ++i) {
    if (name == m[i].name) return static_cast<int>(i);
  }
  return -1;
}

std::string sweepMetricNames() {
  std::string out;
  for (const SweepMetric& m : sweepMetrics()) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

std::vector<double> sweepMetricValues(const RunResult& r) {
  const TrackingSummary& s = r.metrics;
  return {s.rms_position_error,
          s.max_position_error,
          s.final_position_error,
          s.rms_orientation_error,
          s.settle_time,
          s.peak_speed,
          s.min_sigma_min,
          static_cast<double>(s.saturated_ticks),
          static_cast<double>(s.degraded_ticks),
          static_cast<double>(s.ticks),
          r.sim_time};
}

bool sweepMetricLowerIsBetter(const std::string& name) {
  const int m = findSweepMetric(name);
  if (m >= 0) return sweepMetrics()[static_cast<size_t>(m)].lower_is_better;
  return name != "min_joint_margin";
}

namespace {

constexpr const char* kFinalOrientation = "final_orientation_error_rad";
constexpr const char* kMinMargin = "min_joint_margin";
constexpr const char* kRmsAttitude = "rms_vehicle_attitude_rad";
constexpr const char* kFinalAttitude = "final_vehicle_attitude_rad";
constexpr const char* kPeakTorque = "peak_joint_torque";
constexpr const char* kPeakThrust = "peak_thrust_N";
constexpr const char* kPeakWheel = "peak_wheel_command_rad_s";

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::vector<std::string> withPrefix(const std::vector<std::string>& names, const std::string& prefix) {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    if (startsWith(n, prefix)) out.push_back(n);
  }
  return out;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The kind of a metric name, for the union's order: 0 orientation, 1 tasks, 2 margin,
// 3 vehicle, 4 efforts.
int metricGroup(const std::string& name) {
  if (name == kFinalOrientation) return 0;
  if (startsWith(name, "task_")) return 1;
  if (name == kMinMargin) return 2;
  if (name == kRmsAttitude || name == kFinalAttitude) return 3;
  return 4;
}

// The vehicle's tilt from its roll and pitch (R = Rz(yaw) Ry(pitch) Rx(roll)): the angle
// between its z axis and the world's, atan2(|(R20, R21)|, R22) [rad].
double tilt(double roll, double pitch) {
  const double r20 = -std::sin(pitch), r21 = std::cos(pitch) * std::sin(roll), r22 = std::cos(pitch) * std::cos(roll);
  return std::atan2(std::hypot(r20, r21), r22);
}

}  // namespace

std::vector<std::string> runMetricNames(const std::vector<std::string>& log_columns, bool pose, bool floating_moves) {
  std::vector<std::string> out;
  if (pose && has(log_columns, "ori_err")) out.push_back(kFinalOrientation);
  const std::vector<std::string> errs = withPrefix(log_columns, "err_");
  if (errs.size() > 1) {
    for (const std::string& e : errs) {
      out.push_back("task_" + e.substr(4) + "_rms_error");
      out.push_back("task_" + e.substr(4) + "_final_error");
    }
  }
  if (has(log_columns, "joint_margin")) out.push_back(kMinMargin);
  if (floating_moves && has(log_columns, "vehicle_roll") && has(log_columns, "vehicle_pitch")) {
    out.push_back(kRmsAttitude);
    out.push_back(kFinalAttitude);
  }
  if (!withPrefix(log_columns, "tau_").empty()) out.push_back(kPeakTorque);
  if (!withPrefix(log_columns, "thrust_").empty()) out.push_back(kPeakThrust);
  if (!withPrefix(log_columns, "wheel_cmd_").empty()) out.push_back(kPeakWheel);
  return out;
}

bool isRunMetricName(const std::string& name) {
  auto endsWith = [&name](const std::string& suffix) {
    return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (startsWith(name, "task_") && name.size() > 5 + 10 && (endsWith("_rms_error") || endsWith("_final_error")))
    return true;
  for (const char* n :
       {kFinalOrientation, kMinMargin, kRmsAttitude, kFinalAttitude, kPeakTorque, kPeakThrust, kPeakWheel}) {
    if (name == n) return true;
  }
  return false;
}

void uniteMetricNames(std::vector<std::string>* all, const std::vector<std::string>& more) {
  for (const std::string& n : more) {
    if (has(*all, n)) continue;
    // After the last name of its group or of an earlier one (tasks keep their first-seen order).
    auto at = all->end();
    while (at != all->begin() && metricGroup(*(at - 1)) > metricGroup(n)) --at;
    all->insert(at, n);
  }
}

void RunMetricsObserver::onStart(const Plant& plant, const Config& config) {
  pose_ = config.task == TaskSpace::Pose;
  floating_moves_ = plant.vehicle() && plant.vehicle()->turnsFreely() && !plant.vehicleLocked();
}

// The log blocks and columns of the run's metrics (the controller's blocks need the tick's
// controller, so this waits for the first tick).
void RunMetricsObserver::prepare(const Plant& plant, const TickRecord& tick) {
  prepared_ = true;
  std::vector<std::string> names;
  std::vector<LogColumns> kept;
  for (LogColumns& b : runLogColumns(plant, tick.controller)) {
    if (!b.fill) continue;  // the derived measures: none of them is a metric's source
    names.insert(names.end(), b.names.begin(), b.names.end());
    kept.push_back(std::move(b));
  }
  auto column = [&names](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  auto columnsWith = [&](const std::string& prefix) {
    std::vector<std::size_t> out;
    for (const std::string& n : withPrefix(names, prefix)) out.push_back(column(n));
    return out;
  };
  names_ = runMetricNames(names, pose_, floating_moves_);
  for (const std::string& m : names_) {
    if (m == kFinalOrientation) sources_.push_back({Kind::FinalOrientation, m, {column("ori_err")}});
    if (startsWith(m, "task_") && m.size() > 10 && m.compare(m.size() - 10, 10, "_rms_error") == 0) {
      const std::string task = m.substr(5, m.size() - 15);
      sources_.push_back({Kind::Task, task, {}});
    }
    if (m == kMinMargin) sources_.push_back({Kind::Margin, m, {}});
    if (m == kRmsAttitude) sources_.push_back({Kind::Attitude, m, {column("vehicle_roll"), column("vehicle_pitch")}});
    if (m == kPeakTorque) sources_.push_back({Kind::PeakTorque, m, columnsWith("tau_")});
    if (m == kPeakThrust) sources_.push_back({Kind::PeakThrust, m, columnsWith("thrust_")});
    if (m == kPeakWheel) sources_.push_back({Kind::PeakWheel, m, columnsWith("wheel_cmd_")});
  }
  row_.assign(names.size(), 0.0);
  sum_sq_.assign(sources_.size(), 0.0);
  last_.assign(sources_.size(), 0.0);
  extreme_.assign(sources_.size(), 0.0);
  blocks_ = std::move(kept);
}

void RunMetricsObserver::onTick(const Plant& plant, const TickRecord& tick) {
  if (!prepared_) prepare(plant, tick);
  double* out = row_.data();
  for (const LogColumns& b : blocks_) {
    b.fill(tick, out);
    out += b.names.size();
  }
  ++ticks_;
  for (std::size_t s = 0; s < sources_.size(); ++s) {
    const Source& src = sources_[s];
    if (src.columns.empty()) continue;  // the run's own (values())
    double v = row_[src.columns[0]];
    if (src.kind == Kind::Attitude) v = tilt(row_[src.columns[0]], row_[src.columns[1]]);
    last_[s] = v;
    sum_sq_[s] += v * v;
    if (src.kind == Kind::PeakTorque || src.kind == Kind::PeakThrust || src.kind == Kind::PeakWheel) {
      for (std::size_t c : src.columns) extreme_[s] = std::max(extreme_[s], std::abs(row_[c]));
    }
  }
}

std::map<std::string, double> RunMetricsObserver::values(const RunResult& result) const {
  std::map<std::string, double> out;
  const double n = static_cast<double>(std::max(1L, ticks_));
  for (std::size_t s = 0; s < sources_.size(); ++s) {
    const Source& src = sources_[s];
    switch (src.kind) {
      case Kind::FinalOrientation: out[kFinalOrientation] = last_[s]; break;
      case Kind::Task:
        for (const TaskErrorSummary& t : result.tasks) {
          if (t.name != src.name) continue;
          out["task_" + src.name + "_rms_error"] = t.rms_error;
          out["task_" + src.name + "_final_error"] = t.final_error;
        }
        break;
      case Kind::Margin: out[src.name] = result.min_joint_margin; break;
      case Kind::Attitude:
        out[kRmsAttitude] = std::sqrt(sum_sq_[s] / n);
        out[kFinalAttitude] = last_[s];
        break;
      case Kind::PeakTorque:
      case Kind::PeakThrust:
      case Kind::PeakWheel: out[src.name] = extreme_[s]; break;
    }
  }
  return out;
}

}  // namespace vmsim
