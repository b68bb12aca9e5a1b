// vmsim._core.run: one run of runExperiment, as `vmsim run CONFIG --out OUT` runs it, with its
// outputs read back for Python: the status, summary.json's text and log.csv's columns.
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include <pybind11/stl.h>

#include "core/config/run_size.h"
#include "core/io/output_lock.h"
#include "core/io/text_file.h"
#include "python/bindings.h"
#include "python/interruptible.h"
#include "python/run_outputs.h"
#include "sim/controller_setup.h"
#include "sim/experiment.h"
#include "sim/log/run_log.h"

namespace vmsim::python {

namespace fs = std::filesystem;

TemporaryRunDir::TemporaryRunDir() {
  std::string pattern = (fs::temp_directory_path() / "vmsim-python-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory in " + pattern);
  path_ = pattern;
}

TemporaryRunDir::~TemporaryRunDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void preflight(const Config& config, bool allow_large) {
  const Plant plant(config);
  const RateController controller = makeRateController(config, plant);
  checkRunSize(config, logColumnCount(plant, &controller), allow_large);
}

py::dict runOutputs(const RunResult& r, const std::string& out_dir) {
  py::dict d;
  d["status"] = toString(r.status);
  d["reason"] = r.reason;
  const fs::path summary = fs::path(out_dir) / "summary.json";
  std::string summary_text;
  if (fs::exists(summary) && !readTextFile(summary.string(), &summary_text)) {
    throw std::runtime_error("cannot read " + summary.string());
  }
  d["summary_json"] = summary_text;
  py::list names, columns;
  const fs::path log_path = fs::path(out_dir) / "log.csv";
  if (fs::exists(log_path)) {
    const CsvLog log = readCsvLog(log_path.string());
    for (std::size_t i = 0; i < log.names.size(); ++i) {
      names.append(log.names[i]);
      columns.append(toNumpy(log.columns[i]));
    }
  }
  d["columns"] = names;
  d["arrays"] = columns;
  return d;
}

namespace {

// run(config, out, allow_large): out "" writes into a temporary directory, removed after
// the outputs are read back.
py::dict run(const ConfigInput& input, const std::string& out, bool allow_large) {
  const Config config = loadConfigInput(input);
  std::optional<OutputLock> lock;
  std::optional<TemporaryRunDir> temporary;
  if (out.empty()) {
    temporary.emplace();
  } else {
    preflight(config, allow_large);
    lock.emplace(out);  // a second vmsim on the same directory is refused (ConfigError)
  }
  RunOptions options;
  options.out_dir = out.empty() ? temporary->path() : out;
  options.allow_large = allow_large;
  RunResult result;
  runInterruptibly([&](const std::atomic<bool>* cancel) {
    options.cancel = cancel;
    result = runExperiment(config, options);
  });
  return runOutputs(result, options.out_dir);
}

}  // namespace

void registerRun(py::module_& m) {
  m.def("run", &run, py::arg("config"), py::arg("out"), py::arg("allow_large") = false,
        "Runs an experiment; returns status, reason, summary_json, columns, arrays");
}

}  // namespace vmsim::python
