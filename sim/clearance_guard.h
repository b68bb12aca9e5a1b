// The hard guarantee of the vehicle_altitude and obstacle tasks, beside the joint-range one
// (core/control/joint_limit_guard.h): after the stack, the command zeta is scaled by the
// largest s in [0, 1] for which the state it reaches stays clear, every reading of every
// sensor >= its bound at the end of the horizon T (kinematic mode T = dt: the exact next tick;
// dynamic mode T = dt + braking_time for the low-level loops' lag, with a band kept clear above
// the bound). The state at T is predicted exactly as kinematic mode moves (arm joints
// linearly, the vehicle by its own model) on a scratch copy of the state; s is found by
// bisection (kBisections halvings). Where the robot is already inside a bound (dynamic mode's
// overshoot) the command may keep every reading from getting smaller, nothing more.
// The prediction is skipped where it cannot fail: a fixed-base arm whose obstacle sensors
// measure exact sphere / capsule distances, every reading (at most its range) at least the
// farthest any robot point can move over T (sim/arm_reach.h) above its bound + band.
// Allocates at construction only.
#pragma once

#include <Eigen/Core>

#include "sim/distance_sensors.h"
#include "sim/model/mujoco_model.h"
#include "sim/plant.h"

namespace vmsim {

class ClearanceGuard {
 public:
  static constexpr int kBisections = 12;

  // braking_time, band: dynamic mode's extra horizon [s] and margin [m] (0 in kinematic mode);
  // may_skip false: always predict (for tests of the skipping).
  ClearanceGuard(const Plant& plant, const DistanceSensors& sensors, double braking_time, double band,
                 bool may_skip = true);
  bool active() const { return active_; }
  // Scales zeta in place (a copy of it is kept to scale from); returns true when it did.
  // `now`: the sensors' readings at the current state.
  bool apply(Plant* plant, const DistanceSensors& now, double dt, Eigen::VectorXd* zeta);
  // How many apply() calls found the command clear without predicting the state.
  long predictionsSkipped() const { return skipped_; }

 private:
  // Whether the state reached by s zeta over T is clear (every reading >= bound + band, or no
  // smaller than now where now is inside).
  bool clearAt(Plant* plant, const DistanceSensors& now, double s, double T, const Eigen::VectorXd& zeta);

  // Whether every reading stays above its floor whatever the command does within s = 1 over
  // T: obstacle clearances by the arm's reach, altitudes by how far the vehicle origin moves.
  bool certainlyClear(const Plant& plant, const DistanceSensors& now, double T, const Eigen::VectorXd& zeta) const;

  bool active_ = false;
  std::vector<double> reach_;    // per arm joint (sim/arm_reach.h); empty: clearances not skipped
  bool altitude_skips_ = false;  // a floating base: its origin moves at most |nu| T
  long skipped_ = 0;
  double braking_time_, band_;
  DistanceSensors predicted_;
  DataPtr scratch_;
  Eigen::VectorXd nu_, qdot_;  // the scaled command's parts
};

}  // namespace vmsim
