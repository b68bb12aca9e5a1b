// Helpers for sim tests: configs written inline, resolved against the repo's configs/.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/config.h"
#include "tests/repo_path.h"

namespace vmsim::testing {

// A config from YAML text; relative paths resolve against configs/ (so "../mjcf/x.xml" works).
inline Config inlineConfig(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  return loadConfigString(yaml, "inline.yaml", repoPath("configs"), sets);
}

inline Config shippedConfig(const std::string& name, const std::vector<std::string>& sets = {}) {
  return loadConfigFile(repoPath("configs/" + name), sets);
}

}  // namespace vmsim::testing
