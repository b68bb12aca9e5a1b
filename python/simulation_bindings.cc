// vmsim._core.Simulation: an Experiment (sim/experiment.h) stepped from Python. state() reads
// the prepared tick; step(zeta) ends it with the caller's command; result() writes the
// outputs, as a run does.
#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "core/io/output_lock.h"
#include "python/bindings.h"
#include "python/run_outputs.h"
#include "sim/experiment.h"

namespace vmsim::python {

namespace {

// The state of the prepared tick: copies, so a state kept in a list stays what it was.
struct TickState {
  long k = 0;
  double t = 0;
  py::array_t<double> q, zeta, builtin_zeta, jacobian, error, target_velocity;
  py::array_t<double> ee_position, ee_rotation, target_position, target_rotation;
  py::object vehicle_position = py::none(), vehicle_rotation = py::none();
};

// A read-only array over C++ memory (Eigen's column-major layout), kept alive by `base`.
template <typename Derived>
py::array_t<double> liveView(const Eigen::DenseBase<Derived>& m, const py::object& base) {
  constexpr py::ssize_t d = sizeof(double);
  py::array_t<double> a = Derived::IsVectorAtCompileTime
                              ? py::array_t<double>({py::ssize_t(m.size())}, {d}, m.derived().data(), base)
                              : py::array_t<double>({py::ssize_t(m.rows()), py::ssize_t(m.cols())},
                                                    {d, d * py::ssize_t(m.rows())}, m.derived().data(), base);
  a.attr("flags").attr("writeable") = false;
  return a;
}

// The live view (Simulation.live): the arrays of TickState over the simulation's buffers,
// showing the prepared tick whatever tick that is now; t and k read at access.
struct LiveState : TickState {
  py::object sim;
};

// One call at a time: the GIL is released while C++ runs, so a second Python thread could
// otherwise enter the same Experiment.
class BusyGuard {
 public:
  explicit BusyGuard(std::atomic<bool>* busy) : busy_(busy) {
    if (busy_->exchange(true)) throw std::runtime_error("vmsim.Simulation is in use by another thread");
  }
  ~BusyGuard() { busy_->store(false); }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::atomic<bool>* busy_;
};

class Simulation {
 public:
  Simulation(const ConfigInput& input, const std::string& out, bool allow_large) : config_(loadConfigInput(input)) {
    if (out.empty()) {
      temporary_.emplace();
    } else {
      preflight(config_, allow_large);
      lock_.emplace(out);
    }
    RunOptions options;
    options.out_dir = out.empty() ? temporary_->path() : out;
    options.allow_large = allow_large;
    out_dir_ = options.out_dir;
    experiment_ = std::make_unique<Experiment>(config_, options);
    refreshFrames();
  }

  bool done() const { return finished_ || experiment_->done(); }
  int nzeta() const { return experiment_->plant().nzeta(); }
  std::vector<std::string> dofNames() const { return experiment_->plant().dofNames(); }
  double controlPeriod() const { return experiment_->controlPeriod(); }

  TickState state() {
    const BusyGuard guard(&busy_);
    requireRunning("state");
    const Experiment& e = *experiment_;
    const Task& ee = e.controller().eeTask();
    TickState s;
    s.k = e.tickIndex();
    s.t = e.time();
    s.q = toNumpy(e.armPositions());
    s.zeta = toNumpy(e.lastZeta());
    s.builtin_zeta = toNumpy(e.builtinZeta());
    s.jacobian = toNumpy(ee.jacobian());
    s.error = toNumpy(ee.error());
    s.target_velocity = toNumpy(ee.feedforward());
    const Frame f = e.plant().endEffector();
    s.ee_position = toNumpy(Eigen::VectorXd(f.p));
    s.ee_rotation = toNumpy(Eigen::MatrixXd(f.R));
    s.target_position = toNumpy(Eigen::VectorXd(e.target().p));
    s.target_rotation = toNumpy(Eigen::MatrixXd(e.target().R));
    const Plant& p = e.plant();
    if (p.vehicle() && !p.vehicleLocked()) {
      s.vehicle_position = toNumpy(Eigen::VectorXd(p.vehicle()->position(p.data())));
      s.vehicle_rotation = toNumpy(Eigen::MatrixXd(p.vehicle()->rotation(p.data())));
    }
    return s;
  }

  // zeta: None = the built-in law's command.
  void step(const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& zeta) {
    const BusyGuard guard(&busy_);
    requireRunning("step");
    if (!zeta) {
      const py::gil_scoped_release release;
      experiment_->advance();
      refreshFrames();
      return;
    }
    if (zeta->ndim() != 1 || zeta->shape(0) != nzeta()) {
      throw std::invalid_argument("step: zeta must be a 1-D array of " + std::to_string(nzeta()) +
                                  " values (the DOFs " + std::to_string(nzeta()) + "), got shape " + shapeText(*zeta));
    }
    command_ = Eigen::Map<const Eigen::VectorXd>(zeta->data(), nzeta());
    const py::gil_scoped_release release;
    experiment_->advance(command_);
    refreshFrames();
  }

  // The live view: read-only arrays over the simulation's own buffers (no copy per tick).
  // `self` is the Python object of this Simulation, the arrays' base (it stays alive while
  // they do).
  LiveState live(const py::object& self) {
    const Experiment& e = *experiment_;
    const Task& ee = e.controller().eeTask();
    LiveState s;
    s.sim = self;
    s.q = liveView(e.armPositions(), self);
    s.zeta = liveView(e.lastZeta(), self);
    s.builtin_zeta = liveView(e.builtinZeta(), self);
    s.jacobian = liveView(ee.jacobian(), self);
    s.error = liveView(ee.error(), self);
    s.target_velocity = liveView(ee.feedforward(), self);
    s.ee_position = liveView(ee_.p, self);
    s.ee_rotation = liveView(ee_.R, self);
    s.target_position = liveView(e.target().p, self);
    s.target_rotation = liveView(e.target().R, self);
    if (movingVehicle()) {
      s.vehicle_position = liveView(vehicle_.p, self);
      s.vehicle_rotation = liveView(vehicle_.R, self);
    }
    return s;
  }
  long tickIndex() const { return experiment_->tickIndex(); }
  double time() const { return experiment_->time(); }

  py::dict result() {
    const BusyGuard guard(&busy_);
    if (finished_) throw std::runtime_error("result: already called (the outputs are written once)");
    RunResult r;
    {
      const py::gil_scoped_release release;
      r = experiment_->finish();
    }
    finished_ = true;
    return runOutputs(r, out_dir_);
  }

 private:
  void requireRunning(const char* what) const {
    if (finished_) throw std::runtime_error(std::string(what) + ": result() has ended the run");
    if (experiment_->done()) throw std::runtime_error(std::string(what) + ": the run is done; call result()");
  }
  static std::string shapeText(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

  bool movingVehicle() const {
    const Plant& p = experiment_->plant();
    return p.vehicle() && !p.vehicleLocked();
  }
  // The frames the loop computes but does not keep, for the live view.
  void refreshFrames() {
    const Plant& p = experiment_->plant();
    ee_ = p.endEffector();
    if (movingVehicle()) vehicle_ = {p.vehicle()->position(p.data()), p.vehicle()->rotation(p.data())};
  }

  Config config_;
  Frame ee_, vehicle_;
  std::optional<TemporaryRunDir> temporary_;  // declared before the experiment: removed after it
  std::optional<OutputLock> lock_;
  std::string out_dir_;
  std::unique_ptr<Experiment> experiment_;
  Eigen::VectorXd command_;
  std::atomic<bool> busy_{false};
  bool finished_ = false;
};

// The array fields of State and LiveState.
template <typename T>
void arrayFields(py::class_<T>* c) {
  c->def_readonly("q", &T::q)
      .def_readonly("zeta", &T::zeta)
      .def_readonly("builtin_zeta", &T::builtin_zeta)
      .def_readonly("jacobian", &T::jacobian)
      .def_readonly("error", &T::error)
      .def_readonly("target_velocity", &T::target_velocity)
      .def_readonly("ee_position", &T::ee_position)
      .def_readonly("ee_rotation", &T::ee_rotation)
      .def_readonly("target_position", &T::target_position)
      .def_readonly("target_rotation", &T::target_rotation)
      .def_readonly("vehicle_position", &T::vehicle_position)
      .def_readonly("vehicle_rotation", &T::vehicle_rotation);
}

}  // namespace

void registerSimulation(py::module_& m) {
  py::class_<TickState> state(m, "State", "The prepared control tick, copied (docs/python.md)");
  state.def_readonly("k", &TickState::k).def_readonly("t", &TickState::t);
  arrayFields(&state);
  py::class_<LiveState> live(m, "LiveState", "The prepared control tick, read-only views that follow the simulation");
  live.def_property_readonly("k", [](const LiveState& s) { return s.sim.cast<const Simulation&>().tickIndex(); })
      .def_property_readonly("t", [](const LiveState& s) { return s.sim.cast<const Simulation&>().time(); });
  arrayFields(&live);
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const ConfigInput&, const std::string&, bool>(), py::arg("config"), py::arg("out"),
           py::arg("allow_large") = false)
      .def_property_readonly("done", &Simulation::done)
      .def_property_readonly("nzeta", &Simulation::nzeta)
      .def_property_readonly("dof_names", &Simulation::dofNames)
      .def_property_readonly("control_period", &Simulation::controlPeriod)
      .def("state", &Simulation::state)
      .def_property_readonly("live", [](const py::object& self) { return self.cast<Simulation&>().live(self); })
      .def("step", &Simulation::step, py::arg("zeta") = py::none())
      .def("_result", &Simulation::result);
}

}  // namespace vmsim::python
