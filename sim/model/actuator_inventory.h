// What a model's actuators are and what they drive, read from MuJoCo's gain/bias parameters
// (so <position>, <velocity>, <motor> and the <general> forms Menagerie writes are alike):
//   force = gain0 * ctrl + bias0 + bias1 * L + bias2 * L_dot,  L = gear * q (joint transmission)
//   position-like: fixed gain > 0, affine bias with bias1 < 0 (a spring to the reference)
//   velocity:      fixed gain > 0, affine bias with bias1 = 0, bias2 < 0
//   motor:         fixed gain, no bias (force = gain0 * ctrl)
// Anything else (muscles, user dynamics, integrators, tendon or site transmissions) is Other.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace vmsim {

enum class ActuatorKind { Position, Velocity, Motor, Other };
const char* toString(ActuatorKind k);

struct ActuatorInfo {
  int id = -1;
  std::string name;  // "actuator<id>" when unnamed
  ActuatorKind kind = ActuatorKind::Other;
  int joint = -1;      // the joint it drives (joint transmission), else -1
  std::string target;  // "joint 'j1'", "site 'thrust'", "tendon 'split'", ...
  double gear = 1;     // gear[0]
};

std::vector<ActuatorInfo> actuatorInventory(const mjModel* m);

// The ctrl at which a position-like actuator exerts no force at joint position q moving at
// qdot: -(bias0 + bias1 gear q + bias2 gear qdot) / gain0 (for <position kp kv>: gear q +
// (kv/kp) gear qdot; the velocity term removes the damping's lag of kv/kp seconds), and
// the ctrl that commands joint velocity qdot on a velocity actuator; MuJoCo's ctrl units.
double positionCtrl(const mjModel* m, int actuator, double q, double qdot = 0);
// The q at which positionCtrl(m, actuator, q, qdot) = ctrl (its inverse in q).
double positionForCtrl(const mjModel* m, int actuator, double ctrl, double qdot = 0);
double velocityCtrl(const mjModel* m, int actuator, double qdot);
// The ctrl that makes a motor apply joint torque tau (through gear and gain).
double motorCtrl(const mjModel* m, int actuator, double tau);

}  // namespace vmsim
