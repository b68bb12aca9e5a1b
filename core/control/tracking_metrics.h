// Run metrics accumulated once per control tick (no allocation per tick).
#pragma once

#include <algorithm>
#include <limits>

namespace vmsim {

struct TrackingSummary {
  double rms_position_error = 0.0;     // [m] over all ticks
  double max_position_error = 0.0;     // [m]
  double final_position_error = 0.0;   // [m] at the last tick
  double rms_orientation_error = 0.0;  // [rad]
  double settle_time = 0.0;            // [s] first tick from which on the error stays < threshold
                                       // (the first tick's time if it always was); NaN if never
  double peak_speed = 0.0;             // max |zeta_i| over DOFs and ticks [rad/s or m/s]
  double min_sigma_min = std::numeric_limits<double>::infinity();
  long saturated_ticks = 0;  // ticks where velocity limits scaled the command
  long degraded_ticks = 0;   // ticks where the solver reported degraded/failed
  long ticks = 0;
};

class TrackingMetrics {
 public:
  explicit TrackingMetrics(double settle_threshold) : settle_threshold_(settle_threshold) {}
  void add(double t, double pos_err, double ori_err, double peak_abs_zeta, bool saturated, bool degraded);
  TrackingSummary summary() const;
  // Folds a sigma_min into the run's smallest (+inf before the first): the measures are
  // computed off the control thread (sim/log/run_log.h), which hands over their minimum.
  void lowerSigmaMin(double sigma_min) { s_.min_sigma_min = std::min(s_.min_sigma_min, sigma_min); }

 private:
  double settle_threshold_;
  double sum_sq_pos_ = 0.0, sum_sq_ori_ = 0.0;
  double settle_time_ = 0.0;  // [s] first tick below the threshold after the last one at or above
  bool last_exceeded_ = false;
  TrackingSummary s_;
};

}  // namespace vmsim
