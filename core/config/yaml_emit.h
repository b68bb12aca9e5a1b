// YAML text for the files vmsim writes (the effective config): the text yaml-cpp's Emitter
// gives with sequences in flow style (SetSeqFormat(YAML::Flow)), without its per-scalar
// pattern matching for the scalars configs are made of (numbers, names, absolute paths).
// Maps keep the style they were parsed with (a map written {a: 1} stays on its line, as
// yaml-cpp emits it); every sequence is written [a, b]. Anything else (a scalar that needs
// quotes, a tag) is written by yaml-cpp's Emitter itself, so the text is yaml-cpp's either way
// (tests/core/config/yaml_emit_test.cc compares the two).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace vmsim {

// Appends the entry "key: value" of a block map indented by `indent` spaces, every line ending
// in "\n" (a block map value on the following lines, indented two more).
void appendYamlEntry(std::string* out, const std::string& key, const YAML::Node& value, int indent);

}  // namespace vmsim
