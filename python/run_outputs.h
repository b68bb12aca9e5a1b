// A run's outputs as Python gets them (python/run_bindings.cc), shared by run() and
// Simulation.result().
#pragma once

#include <string>

#include "python/bindings.h"
#include "sim/experiment.h"

namespace vmsim::python {

// A fresh directory under the system's temporary directory, removed with its files on
// destruction (runs without `out` write their log there, to read it back).
class TemporaryRunDir {
 public:
  TemporaryRunDir();
  ~TemporaryRunDir();
  TemporaryRunDir(const TemporaryRunDir&) = delete;
  TemporaryRunDir& operator=(const TemporaryRunDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// What `vmsim check` checks (the model, the controller's settings, the run-size limits),
// before an output directory is created: bad input writes nothing, as in the CLI.
void preflight(const Config& config, bool allow_large);

// {status, reason, summary_json (summary.json's text), columns (log.csv's names), arrays
// (one numpy array per column)} of a run that wrote into out_dir.
py::dict runOutputs(const RunResult& r, const std::string& out_dir);

}  // namespace vmsim::python
