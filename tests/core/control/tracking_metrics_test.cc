#include "core/control/tracking_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(TrackingMetrics, RmsMaxFinalAndSettleTime) {
  TrackingMetrics m(0.1);
  const double errs[] = {0.5, 0.3, 0.05, 0.2, 0.05, 0.01};
  for (int k = 0; k < 6; ++k) {
    m.add(0.1 * k, errs[k], 0.0, 1.0 + k, k == 2, false);
    m.lowerSigmaMin(0.5 - 0.01 * k);
  }
  const TrackingSummary s = m.summary();
  double sq = 0;
  for (double e : errs) sq += e * e;
  EXPECT_NEAR(s.rms_position_error, std::sqrt(sq / 6), 1e-15);
  EXPECT_EQ(s.max_position_error, 0.5);
  EXPECT_EQ(s.final_position_error, 0.01);
  EXPECT_NEAR(s.settle_time, 0.4, 1e-15);  // the first tick below after the last one above (0.3)
  EXPECT_EQ(s.peak_speed, 6.0);
  EXPECT_NEAR(s.min_sigma_min, 0.45, 1e-15);
  EXPECT_EQ(s.saturated_ticks, 1);
  EXPECT_EQ(s.ticks, 6);
}

TEST(TrackingMetrics, NeverSettledIsNaN) {
  TrackingMetrics m(0.1);
  m.add(0.0, 0.05, 0, 0, false, false);
  m.add(0.1, 0.5, 0, 0, false, false);
  EXPECT_TRUE(std::isnan(m.summary().settle_time));
}

TEST(TrackingMetrics, AlwaysBelowTheThresholdSettlesAtTheFirstTick) {
  TrackingMetrics m(0.1);
  m.add(0.0, 0.05, 0, 0, false, false);
  m.add(0.1, 0.02, 0, 0, false, false);
  EXPECT_EQ(m.summary().settle_time, 0.0);
}

}  // namespace
}  // namespace vmsim
