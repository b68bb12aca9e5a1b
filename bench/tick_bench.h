// Per-tick costs of vmsim's controller (measured, never asserted in tests):
//  - the controller tick over a recorded sequence of states: plant.jacobian (mj_jacSite +
//    column selection) + RateController::tick (error, law, solve, status, limits), the
//    kinematics (mj_kinematics + mj_comPos) that the simulation step computes anyway timed
//    apart; and the same with RateController::measures() on every tick, as a run that logs
//    every tick computes them (sigma_min, manipulability, condition); best of `repeats`;
//  - DH chains of any number of joints (dhChainConfig), for the cost against DOF;
//  - the kinematic-mode floor: mj_kinematics + mj_comPos + mj_jacSite alone.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/config/config.h"
#include "core/control/target.h"

namespace vmsim {

// The states a kinematic closed-loop run of `config` visits, one per control tick.
struct TickStates {
  std::vector<Eigen::VectorXd> q;   // arm joint positions
  std::vector<TargetState> target;  // the target at that tick
};
TickStates recordTickStates(const Config& config, int ticks);

struct TickCost {
  int dof = 0;
  double tick_us = 0;         // plant.jacobian + RateController::tick [us]
  double logged_tick_us = 0;  // the same + RateController::measures() [us]
  double kinematics_us = 0;   // mj_kinematics + mj_comPos at the same states [us]
};
TickCost benchmarkTick(const Config& config, const TickStates& states, int repeats);

// A DH arm of `dof` revolute joints (alternating twists, 0.9 m total reach, a 6-D pose task,
// method dls, the default experiment's circle and gains) as a config, MJCF generated.
Config dhChainConfig(int dof);

struct KinematicFloor {
  double floor_us = 0;  // mj_kinematics + mj_comPos + mj_jacSite per tick [us]
  double tick_us = 0;   // the whole kinematic-mode loop per control tick, no log [us]
};
KinematicFloor benchmarkKinematicFloor(const Config& config, int ticks, int repeats);

}  // namespace vmsim
