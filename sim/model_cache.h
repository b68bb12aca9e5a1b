// Compiled MuJoCo models shared read-only within a process. A sweep of many short runs
// compiles each distinct model once (mj_loadXML parses and compiles: milliseconds) and each
// run starts from a private copy (mj_copyModel: a memcpy of the model's buffer), so the runs
// are exactly the runs of freshly compiled models. The key is the MJCF file's path, or the
// MJCF text generated from the DH table.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "core/config.h"
#include "sim/mujoco_model.h"

namespace vmsim {

// The model of `config.model`: the MJCF file, or the MJCF generated from the DH table.
// Throws std::runtime_error as loadMjcfFile / loadMjcfString.
ModelPtr loadConfigModel(const Config& config);

// A private, writable copy of a compiled model.
ModelPtr copyModel(const mjModel* m);

class ModelCache {
 public:
  // The compiled model of `config.model`, compiled on the first request for its key.
  // Thread-safe; the returned model is shared: read it (copyModel), never write it.
  std::shared_ptr<const mjModel> get(const Config& config);
  std::size_t size() const;  // distinct models compiled so far

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const mjModel>> models_;
};

}  // namespace vmsim
