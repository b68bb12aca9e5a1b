// The one schema of a vmsim experiment config: every key with its type, default, unit,
// allowed range and meaning (moveit_servo style). Validation of a YAML tree against it
// reports file:line, the key, the value and what is allowed, and suggests the nearest key.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.h"

namespace vmsim {

enum class ValueType {
  Number,        // a real number
  Integer,       // a whole number
  Bool,          // true | false
  String,        // free text
  Choice,        // one of `choices`
  Path,          // a file path, relative to the config file
  Vector3,       // [x, y, z]
  NumberOrList,  // a number, or a list of numbers (one per DOF / task row)
  NumberList,    // a list of numbers
  StringList,    // a list of strings
  PathList,      // a list of directory paths, each relative to the config file
  Waypoints,     // a list of {t: s, p: [x, y, z]}
  DhTable,       // a path to a DH table YAML file, or an inline list of DH rows
  TaskList,      // a list of {type: <task type>, ...} (core/config/task_config.h checks the elements)
};

struct SchemaEntry {
  const char* key;  // dotted path, e.g. "controller.gain"
  ValueType type;
  const char* default_yaml;  // default as YAML text; "" = no default (optional, or required)
  const char* unit;          // "" where unitless
  const char* description;
  double min = -1e300;  // allowed range for numbers (each element of lists)
  double max = 1e300;
  bool min_exclusive = false;
  std::string choices = "";  // Choice: "a|b|c", from the name table in core/choices.h
  bool required = false;
};

// The schema table, in documentation order.
const std::vector<SchemaEntry>& configSchema();
const SchemaEntry* findSchemaEntry(const std::string& key);

// Where a key's value came from, for error messages: "configs/a.yaml:12" or "--set a.b=1".
struct ValueOrigins {
  std::string file;                              // the config file name as given
  std::map<std::string, std::string> overrides;  // key -> the --set text that set it
  std::string describe(const std::string& key, const YAML::Node& node) const;
};

// Checks every key of `root` against the schema: unknown keys (with the nearest valid key),
// types, ranges and choices. Throws ConfigError on the first problem.
void validateConfigTree(const YAML::Node& root, const ValueOrigins& origins);

// Applies "a.b.c=value" (value parsed as YAML) to the tree; records it in origins.
// Throws ConfigError when the text has no '=' or the value is not valid YAML.
void applyOverride(YAML::Node root, const std::string& assignment, ValueOrigins* origins);

// The schema as a Markdown table (for the README and `vmsim schema`).
std::string schemaMarkdown();

// `text` as an error message quotes it: unchanged up to 80 characters, else its first 60, an
// ellipsis and its length ("xxxx... (2000126 characters)"), so a huge value cannot flood the
// terminal with one line. Control characters (a CR, a form feed, NUL, ...) are written as
// \xNN, so a quoted value can never rewrite the terminal line the message is on.
std::string clipForMessage(const std::string& text);

// A YAML value as one line of flow-style text ("[1, 2]", "{a: 1}", "dls"), for messages
// and sweep labels.
std::string valueText(const YAML::Node& node);

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace vmsim
