#include "sweep/sweep_metrics.h"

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

}  // namespace vmsim
