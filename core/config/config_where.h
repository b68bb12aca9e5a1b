// Where a config value came from, for messages: the schema's own number reader (validation and
// the typed config read numbers alike, so what passed validation always converts; yaml-cpp's
// conversion differs on '0x1' or '2.0'), FILE:LINE:COLUMN of a YAML node, and the place to name
// for a key that was not given.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config/config.h"

namespace vmsim {

// The number in a scalar node, as the schema accepts it: decimal (no hex, no inf/nan text),
// finite, nothing after it. False otherwise.
bool readNumber(const YAML::Node& n, double* out);

// "FILE:LINE:COLUMN" of a node; FILE:1:1 (the document) when the node has no mark.
std::string markText(const std::string& file, const YAML::Node& node);

// Config::describeKey(key), or, when the file does not give `key`, the place of `instead` (the
// key it applies to: vehicle.type for the default vehicle.body):
//   "file:line:col: key 'vehicle.type' (with the default vehicle.body: vehicle)".
std::string describeKeyOr(const Config& c, const std::string& key, const std::string& instead);

}  // namespace vmsim
