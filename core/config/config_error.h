// Bad input (exit 2): a config key, a model, an input file or an output directory that cannot
// be used. The message names the source (file:line or the --set argument), the key, the value
// and what is expected. Thrown only at the edges (config, model loading, files); the control
// core asserts its preconditions instead.
#pragma once

#include <stdexcept>

namespace vmsim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vmsim
