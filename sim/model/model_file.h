// Loading a robot model file the way a user brings it: MJCF (with <include>s) or URDF.
//   - Every file is parsed with tinyxml2 first: not well-formed XML, a missing, repeated or
//     recursive include (sim/model/include_tree.h) is a ConfigError with the file and line
//     (exit 2), before MuJoCo sees it; so is a nan or inf number (sim/model/model_numbers.h).
//   - MJCF written for newer MuJoCo is rewritten in memory by the table of mjcf_compat.h.
//   - URDF: checked by vmsim first (sim/model/urdf_check.h); its mesh paths resolved by vmsim
//     (sim/model/urdf_meshes.h); fixed links stay bodies (<compiler fusestatic="false"/> is
//     added unless the file sets it), so a tool link can be the end effector (model.body);
//     its <material> colours set on the compiled geoms (sim/model/urdf_colors.h).
//   - MuJoCo's own parse and compile errors (missing mesh, zero mass, ...) become a
//     ConfigError "<file>: MuJoCo 2.2.2 cannot load the model: <its message>", with the file
//     and line of the element concerned where MuJoCo names none (sim/model/load_error.h); a
//     keyframe of the wrong length says what it gives and lacks.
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
  // One per kind of rewrite applied, naming every line it concerns. Not printed here: the
  // command that loaded the model reports them.
  std::vector<std::string> warnings;
};

struct ModelFileOptions {
  // model.package_path: directories searched for a URDF's package://PKG/... meshes.
  std::vector<std::string> package_path;
};

// Loads `path` (MJCF or URDF, told apart by the root element). Prints nothing. Throws
// ConfigError.
LoadedModel loadModelFile(const std::string& path, const ModelFileOptions& options = {});

}  // namespace vmsim
