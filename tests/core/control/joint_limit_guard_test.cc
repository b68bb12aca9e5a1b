// The hard range guarantee: after the guard, q + q_dot dt (the exact kinematic step) is in
// [lo, hi] for every limited joint, whatever the command; commands that keep the range are
// untouched; a joint outside its range can only stop or return.
#include "core/control/joint_limit_guard.h"

#include <random>

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(JointLimitGuard, NoJointCanLeaveItsRangeDuringTheControlPeriod) {
  JointRanges r = JointRanges::unlimited(4);
  r.lo << -1, -2, 0, -INFINITY;
  r.hi << 1, 2, 0.5, INFINITY;
  JointLimitGuard guard(r, 2);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 0.01;
  int acted = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd q(4), zeta(6);
    for (int j = 0; j < 4; ++j)
      q[j] = r.limited(j) ? r.lo[j] + (r.hi[j] - r.lo[j]) * (0.5 + 0.5 * u(rng)) : 10 * u(rng);
    for (int i = 0; i < 6; ++i) zeta[i] = 300 * u(rng);
    const Eigen::VectorXd before = zeta;
    const bool changed = guard.apply(q, dt, &zeta);
    acted += changed ? 1 : 0;
    EXPECT_EQ(zeta.head(2), before.head(2));  // vehicle DOFs are not joints
    EXPECT_EQ(zeta[5], before[5]);            // unlimited joint
    for (int j = 0; j < 3; ++j) {
      const double next = q[j] + zeta[2 + j] * dt;
      EXPECT_GE(next, r.lo[j] - 1e-12);
      EXPECT_LE(next, r.hi[j] + 1e-12);
      // only the offending entries change, and only to the bound
      if (zeta[2 + j] != before[2 + j]) {
        EXPECT_LT(std::abs(zeta[2 + j]), std::abs(before[2 + j]));
      }
    }
    EXPECT_EQ(changed, zeta != before);
  }
  EXPECT_GT(acted, 100);
  EXPECT_LT(acted, 2000);
}

TEST(JointLimitGuard, AJointOutsideItsRangeMayOnlyStopOrReturn) {
  JointRanges r = JointRanges::unlimited(1);
  r.lo << 0;
  r.hi << 1;
  JointLimitGuard guard(r, 0);
  Eigen::VectorXd q(1), zeta(1);
  q << 1.2;
  zeta << 5;
  EXPECT_TRUE(guard.apply(q, 0.01, &zeta));
  EXPECT_EQ(zeta[0], 0.0);
  zeta << -5;
  EXPECT_FALSE(guard.apply(q, 0.01, &zeta));
  EXPECT_EQ(zeta[0], -5.0);
}

TEST(JointLimitGuard, BrakingTimeLengthensTheHorizon) {
  JointRanges r = JointRanges::unlimited(1);
  r.lo << -1;
  r.hi << 1;
  JointLimitGuard guard(r, 0, 0.04);
  Eigen::VectorXd q(1), zeta(1);
  q << 0.9;
  zeta << 100;
  guard.apply(q, 0.01, &zeta);
  EXPECT_NEAR(zeta[0], 0.1 / 0.05, 1e-12);
}

}  // namespace
}  // namespace vmsim
