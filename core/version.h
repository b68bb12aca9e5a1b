// The version of this vmsim build: "<project version>-g<git describe --tags --always --dirty>"
// taken when it was built, e.g. "0.1.0-g1ef6844-dirty", or "0.1.0 (not a git checkout)"
// where the sources were not a git checkout (cmake/vmsim_version.cmake).
#pragma once

namespace vmsim {

const char* buildVersion();

}  // namespace vmsim
