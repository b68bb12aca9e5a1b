// MuJoCo's load errors in the terms of the user's files. MuJoCo 2.2.2 names no line for many
// errors ("repeated name in key array ... Object name = home", "key 1: invalid qpos size",
// every compile error of a URDF) and names vmsim's in-memory mesh files by their rewritten
// names; these functions add the file and line of the element concerned, and say what a
// keyframe of the wrong length gives and lacks.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/model/urdf_meshes.h"
#include "sim/model/xml_document.h"

namespace vmsim {

// MuJoCo's message in the user's terms.
struct ExplainedLoadError {
  std::string where;  // "<file>:<line>: <element name='...'>" of the element concerned; "" if unknown
  std::string text;   // MuJoCo's message on one line, mesh names replaced by their paths; for a
                      // repeated name, " (<file>:<line>: <element>, ...; names must be unique ...)"
};
// `where` from MuJoCo's own line ("line = 12", "Element 'x', line 12": the element of that line,
// in the file that has one) or, where MuJoCo names no line, from the object it names
// ("Object name = NAME": the element named NAME; "key N": the N-th <key>).
ExplainedLoadError explainLoadError(const std::string& mujoco_message,
                                    const std::vector<std::unique_ptr<XmlFile>>& files,
                                    const std::vector<MeshFile>& meshes);

// A keyframe of the wrong length: MuJoCo's "key N: invalid <field> size, expected length L".
struct KeyframeSizeError {
  int key = -1;       // N: the keyframe's index over the files
  std::string field;  // qpos, qvel, act, ctrl, mpos or mquat
};
// Parses the message; key = -1 when it is not that error.
KeyframeSizeError parseKeyframeSizeError(const std::string& mujoco_message);

// The N-th <key> of <keyframe> over the files, in file order (nullptr when there is none);
// *file = the file that holds it.
const tinyxml2::XMLElement* findKeyElement(const std::vector<std::unique_ptr<XmlFile>>& files, int n,
                                           const XmlFile** file);

// "<where>: 5 values; allowed: 6 (one per joint coordinate, in model order: j1, ...,
// finger_right); missing: finger_right", `where` naming the key's attribute
// (describeAttribute), `given` its count of values, `m` the model compiled without keyframes.
std::string describeKeyframeSize(const mjModel* m, const std::string& where, size_t given, const std::string& field);

}  // namespace vmsim
