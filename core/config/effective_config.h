// The effective config of a run as YAML: every schema key, in schema order, with the value
// the run used (the config file's, after the --set overrides) or the schema default where
// the file leaves it out, and file paths made absolute so the text runs from any directory.
// Running it gives a byte-identical log (tests/core/config/effective_config_test.cc and
// tests/sim/experiment_test.cc check that).
#pragma once

#include <string>

#include "core/config/config.h"

namespace vmsim {

// `header` is written first as YAML comment lines (each line prefixed "# ").
std::string effectiveConfigYaml(const Config& config, const std::string& header = "");

}  // namespace vmsim
