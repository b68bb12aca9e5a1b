// Bad input (exit 2): a config key, a model, an input file or an output directory that cannot
// be used. The message names the source (file:line or the --set argument), the key, the value
// and what is expected. Thrown only at the edges (config, model loading, files); the control
// core asserts its preconditions instead.
#pragma once

#include <stdexcept>
#include <string>

namespace vmsim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vmsim

namespace vmsim {

// A value that does not fit the model, thrown where the key is known but not the line it was
// given on (the model readers, the vehicles). The layer that holds the config turns it into a
// ConfigError naming the key's file and line: describeKey(key()) + ": " + what().
class KeyError : public std::runtime_error {
 public:
  KeyError(std::string key, const std::string& what) : std::runtime_error(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace vmsim
