// Compiled MuJoCo models shared read-only within a process. A sweep of many short runs
// compiles each distinct model once (reading the file or generating the MJCF from the DH
// table, parsing and compiling: milliseconds) and each run starts from a private copy
// (mj_copyModel: a memcpy of the model's buffer), so the runs are exactly the runs of freshly
// compiled models. The key is the model file's path (with model.package_path), or the MJCF
// text generated from the DH table. The file's rewrite warnings are kept with the model (the
// command reports them; nothing here prints).
// A run that ends hands its model copy and mjData back to the cache (Plant's destructor), and
// the next run of the same model starts from them: mj_copyModel into the copy and
// mj_resetData, the state of a fresh copy and mj_makeData, without allocating the data's ~1-6 MB
// buffer and ~10 MB stack and faulting their pages in again (the larger part of a short run's cost).
#pragma once

#include <cstddef>
#include <deque>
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

// A run's private model copy and its data (both null: none to reuse).
struct RunBuffers {
  ModelPtr model;
  DataPtr data;
};

class ModelCache {
 public:
  // The compiled model of `config.model`, compiled on the first request for its key.
  // Thread-safe; the returned model is shared: read it (copyModel), never write it.
  std::shared_ptr<const LoadedModel> get(const Config& config);
  std::size_t size() const;  // distinct models compiled so far

  // The buffers a run of `compiled` (one of this cache's models) handed back, or null ones.
  // Their contents are the last run's: the taker copies the model and resets the data.
  RunBuffers takeBuffers(const LoadedModel* compiled);
  // Keeps a run's buffers for the next run of `compiled`; the oldest beyond kIdleBuffers are freed.
  void giveBack(const LoadedModel* compiled, RunBuffers buffers);
  static constexpr std::size_t kIdleBuffers = 4;

 private:
  struct IdleBuffers {
    const LoadedModel* compiled;
    RunBuffers buffers;
  };
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const LoadedModel>> models_;
  std::deque<IdleBuffers> idle_;  // oldest first
};

}  // namespace vmsim
