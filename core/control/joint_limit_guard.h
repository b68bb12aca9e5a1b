// The hard joint-range guarantee, applied to the final command of each control period:
// each arm entry of zeta = [nu; q_arm_dot] is clamped to the interval that keeps its joint in
// [lo, hi] over the period T = dt + braking_time,
//   (lo_j + band - q_j) / T  <=  q_dot_j  <=  (hi_j - band - q_j) / T,
// widened to include 0 for a joint already outside (it may stop or return, never go further).
// Kinematic mode (braking_time 0): q + q_dot dt is the exact next position, so no joint can
// leave its range. Dynamic mode: the low-level velocity loop lags by about 1/kv, so
// braking_time covers the distance it travels while the command drops to zero.
// A band > 0 (dynamic mode) keeps the reference that far inside each end, so the joint's own
// overshoot stays inside the range and MuJoCo's limit constraint inactive.
// Per-joint clamping keeps the other joints' commands (a stack with the joint_limits task
// rarely needs it; counting the ticks where it acts shows how often). Does not allocate.
#pragma once

#include <Eigen/Core>

#include "core/control/joint_ranges.h"

namespace vmsim {

class JointLimitGuard {
 public:
  JointLimitGuard(const JointRanges& ranges, int nnu, double braking_time = 0.0, double band = 0.0);
  // Clamps zeta in place; returns true when it changed any entry.
  bool apply(const Eigen::VectorXd& q_arm, double dt, Eigen::VectorXd* zeta) const;
  bool active() const { return ranges_.anyLimited(); }

 private:
  JointRanges ranges_;
  int nnu_;
  double braking_time_;
  double band_;
};

}  // namespace vmsim
