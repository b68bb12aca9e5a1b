// Loading a robot model file the way a user brings it: MJCF (with <include>s) or URDF.
//   - Every file is parsed with tinyxml2 first: not well-formed XML, a missing or recursive
//     include is a ConfigError with the file and line (exit 2), before MuJoCo sees it.
//   - MJCF written for newer MuJoCo is rewritten in memory by the table of mjcf_compat.h.
//   - URDF: fixed links stay bodies (<compiler fusestatic="false"/> is added unless the file
//     sets it), so a tool link can be the end effector (model.body).
//   - MuJoCo's own parse and compile errors (missing mesh, zero mass, wrong keyframe size,
//     ...) become a ConfigError "<file>: MuJoCo 2.2.2 cannot load the model: <its message,
//     with its line/element>" (exit 2).
#pragma once

#include <string>
#include <vector>

#include "sim/model/mujoco_model.h"

namespace vmsim {

enum class ModelFormat { Mjcf, Urdf };
const char* toString(ModelFormat f);

struct LoadedModel {
  ModelPtr model;
  ModelFormat format = ModelFormat::Mjcf;
  std::vector<std::string> warnings;  // one per rewrite applied (already printed to stderr)
};

// Loads `path` (MJCF or URDF, told apart by the root element). Rewrite warnings are printed
// to stderr as "vmsim: warning: ..." and returned. Throws ConfigError.
LoadedModel loadModelFile(const std::string& path);

}  // namespace vmsim
