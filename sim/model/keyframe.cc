#include "sim/model/keyframe.h"

#include "core/config/config_error.h"
#include "core/config/config_schema.h"
#include "sim/model/mujoco_model.h"

namespace vmsim {

InitialKeyframe chooseKeyframe(const mjModel* m, const std::string& requested, bool q0_given) {
  InitialKeyframe k;
  if (!requested.empty()) {
    k.id = mj_name2id(m, mjOBJ_KEY, requested.c_str());
    if (k.id < 0) {
      throw KeyError("model.keyframe", "keyframe '" + clipForMessage(requested) +
                                           "' not found; keyframes are: " + objectNamesNear(m, mjOBJ_KEY, requested));
    }
    k.name = requested;
    k.source = "model.keyframe";
    return k;
  }
  if (q0_given) return k;
  k.id = mj_name2id(m, mjOBJ_KEY, "home");
  if (k.id >= 0) {
    k.name = "home";
    k.source = "default: the model has a 'home' keyframe and neither model.q0 nor model.keyframe is given";
  }
  return k;
}

void applyKeyframe(const mjModel* m, mjData* d, const InitialKeyframe& key) {
  if (key.id < 0) return;
  mj_resetDataKeyframe(m, d, key.id);
  mj_forward(m, d);
}

}  // namespace vmsim
