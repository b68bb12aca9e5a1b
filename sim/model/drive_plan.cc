#include "sim/model/drive_plan.h"

#include <algorithm>

#include "core/config/config_schema.h"
#include "sim/model/kinematic_chain.h"

namespace vmsim {
namespace {

std::string names(const std::vector<ActuatorInfo>& inv, const std::vector<int>& ids) {
  std::string s;
  for (int a : ids) s += (s.empty() ? "" : ", ") + inv[static_cast<size_t>(a)].name;
  return s;
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

DrivePlan planDrive(const mjModel* m, const std::vector<int>& joints, const std::vector<int>& vehicle_actuators,
                    LowLevelDrive requested, const std::string& where) {
  const std::vector<ActuatorInfo> inv = actuatorInventory(m);
  DrivePlan p;
  p.requested = requested;
  p.joint_actuator.assign(joints.size(), -1);
  p.joint_kind.assign(joints.size(), ActuatorKind::Other);
  std::vector<int> on_joints;  // every actuator acting on a controlled joint
  bool all_ok = true;
  for (size_t i = 0; i < joints.size(); ++i) {
    std::vector<int> mine;
    for (const ActuatorInfo& a : inv) {
      if (a.joint == joints[i] && !contains(vehicle_actuators, a.id)) mine.push_back(a.id);
    }
    on_joints.insert(on_joints.end(), mine.begin(), mine.end());
    std::string problem;
    if (mine.empty())
      problem = "joint '" + jointName(m, joints[i]) + "' has no actuator";
    else if (mine.size() > 1)
      problem = "joint '" + jointName(m, joints[i]) + "' has " + std::to_string(mine.size()) + " actuators (" +
                names(inv, mine) + ")";
    else if (inv[static_cast<size_t>(mine[0])].kind == ActuatorKind::Other) {
      problem = "joint '" + jointName(m, joints[i]) + "' is driven by '" + inv[static_cast<size_t>(mine[0])].name +
                "', which is neither position-like, velocity nor motor";
    }
    if (!problem.empty()) {
      if (all_ok) p.why_torque = problem;
      all_ok = false;
      continue;
    }
    p.joint_actuator[i] = mine[0];
    p.joint_kind[i] = inv[static_cast<size_t>(mine[0])].kind;
  }
  if (requested == LowLevelDrive::Actuators && !all_ok) {
    throw ConfigError(where +
                      ": 'actuators' needs exactly one position, velocity or motor actuator on every "
                      "controlled joint, but " +
                      p.why_torque + "; use 'torque' (vmsim's joint torque loop) or 'auto'");
  }
  p.use_actuators = requested != LowLevelDrive::Torque && all_ok;
  if (!p.use_actuators) {
    std::fill(p.joint_actuator.begin(), p.joint_actuator.end(), -1);
    p.disabled = on_joints;
    std::sort(p.disabled.begin(), p.disabled.end());
    p.disabled.erase(std::unique(p.disabled.begin(), p.disabled.end()), p.disabled.end());
  }
  for (const ActuatorInfo& a : inv) {
    if (!contains(vehicle_actuators, a.id) && !contains(on_joints, a.id)) p.held.push_back(a.id);
  }
  if (!p.disabled.empty()) {
    p.warnings.push_back("low_level.drive '" + std::string(toString(requested)) + "' runs the torque loop" +
                         (p.why_torque.empty() ? "" : " (" + p.why_torque + ")") +
                         "; the model's actuators on the controlled joints (" + names(inv, p.disabled) +
                         ") are switched off so that they do not fight it");
  }
  if (!p.held.empty()) {
    p.warnings.push_back("actuators not on the controlled joints (" + names(inv, p.held) +
                         ") are held at their initial ctrl (the keyframe's, else 0)");
  }
  return p;
}

void disableActuators(mjModel* m, const std::vector<int>& actuators) {
  for (int a : actuators) {
    std::fill(m->actuator_gainprm + mjNGAIN * a, m->actuator_gainprm + mjNGAIN * (a + 1), 0.0);
    std::fill(m->actuator_biasprm + mjNBIAS * a, m->actuator_biasprm + mjNBIAS * (a + 1), 0.0);
    m->actuator_gaintype[a] = mjGAIN_FIXED;
    m->actuator_biastype[a] = mjBIAS_NONE;
  }
}

}  // namespace vmsim
