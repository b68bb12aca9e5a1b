// Compiled MuJoCo models shared read-only within a process. A sweep of many short runs
// compiles each distinct model once (reading the file or generating the MJCF from the DH
// table, parsing and compiling: milliseconds) and each run starts from a private copy
// (mj_copyModel: a memcpy of the model's buffer), so the runs are exactly the runs of freshly
// compiled models. The key is the model file's path (with model.package_path), or the MJCF
// text generated from the DH table. The file's rewrite warnings are kept with the model (the
// command reports them; nothing here prints).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "core/config/config.h"
#include "sim/model/model_file.h"
#include "sim/model/mujoco_model.h"

namespace vmsim {

// The model of `config.model`: the MJCF/URDF file (sim/model/model_file.h), or the MJCF
// generated from the DH table. Throws ConfigError / std::runtime_error as those loaders.
LoadedModel loadConfigModel(const Config& config);

// A private, writable copy of a compiled model. Throws std::runtime_error when out of memory.
ModelPtr copyModel(const mjModel* m);

class ModelCache {
 public:
  // The compiled model of `config.model`, compiled on the first request for its key.
  // Thread-safe; the returned model is shared: read it (copyModel), never write it.
  std::shared_ptr<const LoadedModel> get(const Config& config);
  std::size_t size() const;  // distinct models compiled so far

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const LoadedModel>> models_;
};

}  // namespace vmsim
