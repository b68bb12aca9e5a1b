// The one helper every test binary shares: paths of the repository's shipped files.
#pragma once

#include <string>

namespace vmsim::testing {

// <source dir>/<rel>, e.g. repoPath("configs/default.yaml").
inline std::string repoPath(const std::string& rel) { return std::string(VMSIM_SOURCE_DIR) + "/" + rel; }

}  // namespace vmsim::testing
