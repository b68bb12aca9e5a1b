// vmsim._core.sweep: runSweep (sweep/sweep.h) on the C++ worker threads, as `vmsim sweep`
// runs it; returns results.csv's table. Without `out` nothing is written.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/interruptible.h"
#include "sweep/sweep.h"

namespace vmsim::python {

namespace {

py::dict sweep(const std::string& path, const std::vector<std::string>& sets, int jobs, const std::string& out,
               bool keep_logs, bool allow_large) {
  const SweepSpec spec = loadSweepFile(path, sets);
  SweepSettings s;
  s.out_dir = out;
  s.jobs = jobs;
  s.write_logs = keep_logs && !out.empty();
  s.link_plot = false;  // no error_norm.png is drawn here
  s.allow_large = allow_large;
  SweepOutcome outcome;
  runInterruptibly([&](const std::atomic<bool>* cancel) {
    s.cancel = cancel;
    outcome = runSweep(spec, s);
  });
  py::dict d;
  d["columns"] = outcome.table.columns;
  d["rows"] = outcome.table.rows;
  d["cancelled"] = outcome.cancelled;
  d["jobs"] = outcome.jobs;
  return d;
}

}  // namespace

void registerSweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("path"), py::arg("sets"), py::arg("jobs"), py::arg("out"), py::arg("keep_logs"),
        py::arg("allow_large") = false, "Runs a sweep; returns columns, rows (text cells), cancelled, jobs");
}

}  // namespace vmsim::python
