// Keyframes (<keyframe><key name qpos qvel ctrl .../>) as the initial state: model.keyframe
// names one; with neither model.q0 nor model.keyframe given, a keyframe named "home" is used.
// Applying one resets mjData to it (qpos, qvel, act, ctrl, mocap poses, time).
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace vmsim {

struct InitialKeyframe {
  int id = -1;  // -1: none, the model's qpos0
  std::string name;
  std::string source;  // "model.keyframe" | "default: the model has a 'home' keyframe ..."
};

// Which keyframe starts the run. `requested` empty: "home" if the model has one and
// `q0_given` is false. Throws KeyError (model.keyframe) listing the model's keyframes when a
// requested keyframe does not exist.
InitialKeyframe chooseKeyframe(const mjModel* m, const std::string& requested, bool q0_given);

// Resets d to the keyframe (no-op for id -1), then mj_forward.
void applyKeyframe(const mjModel* m, mjData* d, const InitialKeyframe& key);

}  // namespace vmsim
