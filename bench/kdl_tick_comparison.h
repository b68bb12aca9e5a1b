// The controller tick of vmsim against Orocos KDL's on the same DH arm (benchmark only; built
// when liborocos-kdl-dev is installed). One tick, both sides, from the joint positions q to
// the commanded joint rates: the end-effector pose, the 6-D pose error e, x_dot = v_d + K e,
// the Jacobian, the damped least-squares solve, the status and the velocity limits; vmsim
// also with the singular-value measures (a logged tick), which KDL's SVD gives as part of
// its solve.
//   vmsim: mj_jacSite + RateController::tick (method dls), reading the pose and kinematics
//          that the simulation step has computed (bench/tick_bench.h; their cost,
//          mj_kinematics + mj_comPos, is reported apart);
//   KDL:   ChainFkSolverPos_recursive (KDL has no simulator to get the pose from), KDL::diff,
//          ChainIkSolverVel_wdls::CartToJnt (its own ChainJntToJacSolver + SVD), getSigma.
// Both walk the same sequence of joint states (a kinematic run of the config), so both see
// the same Jacobians; the figures are best of `repeats`, interleaved, per tick [us].
#pragma once

#include "bench/tick_bench.h"
#include "core/config/config.h"

namespace vmsim {

struct KdlTickComparison {
  int dof = 0;
  double vmsim_us = 0;             // the tick: mj_jacSite + RateController::tick
  double vmsim_logged_us = 0;      // the same + RateController::measures() (a logged tick)
  double vmsim_kinematics_us = 0;  // mj_kinematics + mj_comPos (not in vmsim_us)
  double kdl_us = 0;               // the tick: FK + diff + CartToJnt + getSigma + limits
  double kdl_fk_us = 0;            // of which ChainFkSolverPos_recursive
  double max_jacobian_diff = 0;    // max |J_vmsim - J_kdl| over the states (same arm: ~1e-15)
  double max_zeta_diff = 0;        // max |zeta_vmsim - zeta_kdl| (same DLS formula: ~1e-12)
  double ratio() const { return vmsim_us > 0 ? kdl_us / vmsim_us : 0; }
  double loggedRatio() const { return vmsim_logged_us > 0 ? kdl_us / vmsim_logged_us : 0; }
};

// `config` must give the arm as a DH table (model.dh), a pose task and method dls; its target
// and gains drive the sequence of states. Throws std::invalid_argument otherwise.
KdlTickComparison compareTickWithKdl(const Config& config, const TickStates& states, int repeats);

}  // namespace vmsim
