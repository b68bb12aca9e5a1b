// The pieces of the Python module `vmsim._core` (docs/python.md): each file registers its
// functions and classes; the package's Python part (python/vmsim/__init__.py) turns Python
// configs and overrides into the strings these take and wraps the results.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/config/config.h"

namespace vmsim::python {

namespace py = pybind11;

// A config as the Python part passes it: a file path, or YAML (JSON) text from a dict, whose
// relative paths are relative to `base_dir`; `sets` are "key=value" overrides as for --set.
struct ConfigInput {
  std::string path;  // "" when text is given
  std::string text;
  std::string base_dir;
  std::vector<std::string> sets;
};

// Loads and validates (throws ConfigError with the CLI's message).
Config loadConfigInput(const ConfigInput& in);

// A copy of `v` as a 1-D numpy array; of `m` as a 2-D one (row-major).
py::array_t<double> toNumpy(const Eigen::VectorXd& v);
py::array_t<double> toNumpy(const Eigen::MatrixXd& m);
py::array_t<double> toNumpy(const std::vector<double>& v);

void registerRun(py::module_& m);         // python/run_bindings.cc
void registerSimulation(py::module_& m);  // python/simulation_bindings.cc
void registerSweep(py::module_& m);       // python/sweep_bindings.cc

}  // namespace vmsim::python
