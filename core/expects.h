// Preconditions of the control core. The core takes typed parameters that the config layer has
// already validated (every message with its file and line is the config layer's): a violated
// precondition here is a bug in the caller, reported as std::logic_error with the condition,
// never as a config error.
#pragma once

#include <stdexcept>
#include <string>

namespace vmsim {

[[noreturn]] inline void preconditionFailed(const char* condition, const char* what, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": precondition " + condition +
                         " failed: " + what);
}

}  // namespace vmsim

// VMSIM_EXPECTS(condition, "what it means"): throws std::logic_error when condition is false.
#define VMSIM_EXPECTS(condition, what) \
  ((condition) ? void(0) : ::vmsim::preconditionFailed(#condition, what, __FILE__, __LINE__))
