#include "core/control/tracking_metrics.h"

#include <algorithm>
#include <cmath>

namespace vmsim {

void TrackingMetrics::add(double t, double pos_err, double ori_err, double peak_abs_zeta, bool saturated,
                          bool degraded) {
  ++s_.ticks;
  sum_sq_pos_ += pos_err * pos_err;
  sum_sq_ori_ += ori_err * ori_err;
  s_.max_position_error = std::max(s_.max_position_error, pos_err);
  s_.final_position_error = pos_err;
  s_.peak_speed = std::max(s_.peak_speed, peak_abs_zeta);
  if (saturated) ++s_.saturated_ticks;
  if (degraded) ++s_.degraded_ticks;
  const bool exceeded = pos_err >= settle_threshold_;
  if (!exceeded && (last_exceeded_ || s_.ticks == 1)) settle_time_ = t;  // first tick below since
  last_exceeded_ = exceeded;
}

TrackingSummary TrackingMetrics::summary() const {
  TrackingSummary s = s_;
  if (s.ticks > 0) {
    s.rms_position_error = std::sqrt(sum_sq_pos_ / static_cast<double>(s.ticks));
    s.rms_orientation_error = std::sqrt(sum_sq_ori_ / static_cast<double>(s.ticks));
  }
  // Settled at the first tick below the threshold after the last one at or above it.
  s.settle_time = (last_exceeded_ || s.ticks == 0) ? std::nan("") : settle_time_;
  return s;
}

}  // namespace vmsim
