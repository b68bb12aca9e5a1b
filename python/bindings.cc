// The module vmsim._core: the exception type, the version, config loading and the
// registration of run, Simulation and sweep.
#include "python/bindings.h"

#include <stdexcept>

#include <pybind11/stl.h>

#include "core/config/config_error.h"
#include "core/version.h"
#include "sim/model/mujoco_model.h"

namespace vmsim::python {

Config loadConfigInput(const ConfigInput& in) {
  try {
    if (!in.path.empty()) return loadConfigFile(in.path, in.sets);
    return loadConfigString(in.text, "config dict", in.base_dir, in.sets);
  } catch (const std::invalid_argument& e) {  // bad input, as the CLI reports it (exit 2)
    throw ConfigError(e.what());
  }
}

py::array_t<double> toNumpy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> toNumpy(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(a.mutable_data(), m.rows(),
                                                                                     m.cols()) = m;
  return a;
}

py::array_t<double> toNumpy(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace vmsim::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace vmsim::python;
  m.doc() = "vmsim's C++ core: runs, steppable simulations and sweeps (docs/python.md)";
  py::register_exception<vmsim::ConfigError>(m, "ConfigError", PyExc_ValueError);
  m.attr("__version__") = vmsim::buildVersion();
  m.attr("mujoco_version") = vmsim::mujocoVersion();
  py::class_<ConfigInput>(m, "ConfigInput")
      .def(py::init<>())
      .def_readwrite("path", &ConfigInput::path)
      .def_readwrite("text", &ConfigInput::text)
      .def_readwrite("base_dir", &ConfigInput::base_dir)
      .def_readwrite("sets", &ConfigInput::sets);
  registerRun(m);
  registerSimulation(m);
  registerSweep(m);
}
