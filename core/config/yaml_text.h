// YAML text as vmsim reads every YAML input (configs, sweep files, DH tables, --set values):
// yaml-cpp's parse, plus the two checks yaml-cpp leaves out. A key given twice in one mapping
// is kept twice by yaml-cpp and looked up as the first, so the second copy would be validated
// and then silently ignored: here it is an error naming both lines. A tab in the indentation
// gets yaml-cpp's cryptic message ("illegal block entry"); here the message says "tab".
#pragma once

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace vmsim {

// A key given twice in one mapping: its dotted path ("controller.gain", "tasks[1].gain") and
// the marks of the two copies, in file order.
struct DuplicateKey {
  std::string key;
  YAML::Mark first, second;
};

// The first key given twice in a mapping of `node` (depth first, in file order), or none.
// Every node is visited once, so aliases (and alias bombs) cost no more than their anchor.
// `prefix`: the dotted path of `node` itself ("" for a document).
std::optional<DuplicateKey> findDuplicateKey(const YAML::Node& node, const std::string& prefix = "");

// Parses `text`, the contents of `file`. Throws ConfigError (every message ends in `note`):
//   "FILE:L:C: YAML syntax error: MSG" (when line L, or the one before it, indents with a
//   tab: "... MSG: line L indents with a tab; YAML indents with spaces only"),
//   "FILE:L2:C2: key 'K': given twice, at lines L1 and L2; ..." (findDuplicateKey).
YAML::Node parseYamlText(const std::string& text, const std::string& file, const std::string& note = "");

// "key 'K': given twice, at lines L1 and L2; a key may appear once in a mapping, and the second
// copy would be ignored: remove one" (without the place: the caller names it).
std::string duplicateKeyText(const DuplicateKey& d);

}  // namespace vmsim
