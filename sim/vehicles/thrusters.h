// The thrusters of a floating base, read from the model (docs/vehicles.md, "Thrusters"):
// every actuator with a site transmission on a site of the vehicle body is a thruster, at
// any position and orientation. With the site's pose (p_s, R_s) in the vehicle frame, the
// actuator's gear g = [g_f; g_t] (site frame) and its gain k (force = k ctrl), one unit of
// ctrl applies the body-frame wrench about the vehicle origin
//   B_j = k [R_s g_f; p_s x (R_s g_f) + R_s g_t]                                (6 x 1)
// and B = [B_1 ... B_m] (6 x m, rows surge sway heave roll pitch yaw: N, N m per unit ctrl)
// is the thrust allocation matrix: wrench = B ctrl. A DOF is actuated when its unit wrench
// lies in the range of B (pure surge, ..., pure yaw can be produced).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace vmsim {

// surge, sway, heave, roll, pitch, yaw: the rows of B and the names vehicle.dofs uses.
extern const char* const kWrenchDofNames[6];

struct ThrusterLayout {
  std::vector<int> actuators;      // MuJoCo actuator ids, in actuator order
  std::vector<std::string> names;  // their names (actuator<id> when unnamed)
  Eigen::MatrixXd B;               // 6 x m allocation matrix, vehicle frame
  Eigen::VectorXd lo, hi;          // ctrl bounds (ctrlrange; +-infinity when not limited)
  Eigen::VectorXd gain;            // thrust per unit ctrl [N, or N m for a pure-torque gear]
  std::array<bool, 6> actuated{};  // DOF i: e_i in range(B)
  int size() const { return static_cast<int>(actuators.size()); }
  // The actuated DOFs' names, "surge, sway, ..." ("none" when no DOF is actuated).
  std::string actuatedText() const;
};

// The thrusters on body `body`. Throws KeyError (vehicle.body) for an actuator on a site of
// the body that cannot be a thruster (a refsite, a gain or bias that is not a plain force
// per ctrl, actuator dynamics, a ctrlrange without zero).
ThrusterLayout readThrusters(const mjModel* m, int body);

}  // namespace vmsim
