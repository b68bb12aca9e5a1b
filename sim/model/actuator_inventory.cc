#include "sim/model/actuator_inventory.h"

#include "sim/model/kinematic_chain.h"

namespace vmsim {

const char* toString(ActuatorKind k) {
  switch (k) {
    case ActuatorKind::Position: return "position";
    case ActuatorKind::Velocity: return "velocity";
    case ActuatorKind::Motor: return "motor";
    case ActuatorKind::Other: return "other";
  }
  return "other";
}

namespace {

ActuatorKind classify(const mjModel* m, int a) {
  const mjtNum* g = m->actuator_gainprm + mjNGAIN * a;
  const mjtNum* b = m->actuator_biasprm + mjNBIAS * a;
  const int dyn = m->actuator_dyntype[a];
  if (dyn != mjDYN_NONE && dyn != mjDYN_FILTER) return ActuatorKind::Other;
  if (m->actuator_gaintype[a] != mjGAIN_FIXED) return ActuatorKind::Other;
  const int bias = m->actuator_biastype[a];
  if (bias == mjBIAS_NONE) return ActuatorKind::Motor;
  if (bias != mjBIAS_AFFINE || !(g[0] > 0)) return ActuatorKind::Other;
  if (b[1] < 0) return ActuatorKind::Position;
  if (b[1] == 0 && b[2] < 0) return ActuatorKind::Velocity;
  return ActuatorKind::Other;
}

std::string objectName(const mjModel* m, mjtObj type, int id, const char* fallback) {
  const char* n = mj_id2name(m, type, id);
  return n && *n ? n : fallback + std::to_string(id);
}

}  // namespace

std::vector<ActuatorInfo> actuatorInventory(const mjModel* m) {
  std::vector<ActuatorInfo> out;
  for (int a = 0; a < m->nu; ++a) {
    ActuatorInfo i;
    i.id = a;
    i.name = objectName(m, mjOBJ_ACTUATOR, a, "actuator");
    i.gear = m->actuator_gear[6 * a];
    const int trn = m->actuator_trntype[a];
    const int id = m->actuator_trnid[2 * a];
    if (trn == mjTRN_JOINT || trn == mjTRN_JOINTINPARENT) {
      const int type = m->jnt_type[id];
      if (type == mjJNT_HINGE || type == mjJNT_SLIDE) i.joint = id;
      i.target = "joint '" + jointName(m, id) + "'";
    } else if (trn == mjTRN_TENDON) {
      i.target = "tendon '" + objectName(m, mjOBJ_TENDON, id, "tendon") + "'";
    } else if (trn == mjTRN_SITE) {
      i.target = "site '" + objectName(m, mjOBJ_SITE, id, "site") + "'";
    } else {
      i.target = "(other transmission)";
    }
    i.kind = i.joint >= 0 ? classify(m, a) : ActuatorKind::Other;
    out.push_back(i);
  }
  return out;
}

double positionCtrl(const mjModel* m, int a, double q, double qdot) {
  // 0 = gain0 ctrl + bias0 + bias1 gear q + bias2 gear qdot
  const mjtNum* b = m->actuator_biasprm + mjNBIAS * a;
  const double gear = m->actuator_gear[6 * a];
  return -(b[0] + b[1] * gear * q + b[2] * gear * qdot) / m->actuator_gainprm[mjNGAIN * a];
}

double positionForCtrl(const mjModel* m, int a, double ctrl, double qdot) {
  const mjtNum* b = m->actuator_biasprm + mjNBIAS * a;
  const double gear = m->actuator_gear[6 * a];
  return -(m->actuator_gainprm[mjNGAIN * a] * ctrl + b[0] + b[2] * gear * qdot) / (b[1] * gear);
}

double velocityCtrl(const mjModel* m, int a, double qdot) {
  // 0 = gain0 ctrl + bias0 + bias2 gear qdot
  const mjtNum* b = m->actuator_biasprm + mjNBIAS * a;
  return -(b[0] + b[2] * m->actuator_gear[6 * a] * qdot) / m->actuator_gainprm[mjNGAIN * a];
}

double motorCtrl(const mjModel* m, int a, double tau) {
  // tau = gear * gain0 * ctrl
  return tau / (m->actuator_gear[6 * a] * m->actuator_gainprm[mjNGAIN * a]);
}

}  // namespace vmsim
