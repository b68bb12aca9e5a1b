// The newer-MJCF rewrite table: attributes and elements of MuJoCo 2.3 - 3.x that MuJoCo 2.2.2
// (Debian's, the engine vmsim uses) does not parse. Where 2.2.2 has an equivalent, the model
// is rewritten in memory with one warning per rule; where it has none, loading stops with a
// ConfigError naming the file, line, element and what to change. docs/models.md lists them.
#pragma once

#include <string>
#include <vector>

#include "sim/model/xml_document.h"

namespace vmsim {

// One row of the table (for docs/models.md and `vmsim inspect`).
struct CompatRule {
  const char* what;    // e.g. "<option integrator=\"implicitfast\">"
  const char* action;  // what vmsim does
  bool rewritten;      // true: rewritten on load; false: refused (exit 2)
};
const std::vector<CompatRule>& mjcfCompatRules();

// Applies the table to an MJCF model: files[0] is the main file, the others its includes
// (the rules that need the whole model, class defaults and autolimits, look at all of them).
// Rewritten files get `changed = true`; each applied rule appends one warning (with file:line).
void rewriteForMujoco222(const std::vector<XmlFile*>& files, std::vector<std::string>* warnings);

}  // namespace vmsim
