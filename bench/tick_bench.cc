#include "bench/tick_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "bench/stopwatch.h"
#include "core/control/rate_controller.h"
#include "core/solvers/jacobian_measures.h"
#include "sim/controller_setup.h"
#include "sim/distance_sensors.h"
#include "sim/experiment.h"
#include "sim/plant.h"

namespace vmsim {
namespace {

using Clock = BenchClock;

void setArmQ(Plant* plant, const Eigen::VectorXd& q) {
  mjData* d = plant->data();
  const std::vector<int>& adr = plant->armQposAddresses();
  for (size_t i = 0; i < adr.size(); ++i) d->qpos[adr[i]] = q[static_cast<Eigen::Index>(i)];
}

// The distance readings of the current state into in->sensed (none without sensed tasks).
void sense(Plant* plant, DistanceSensors* sensors, TaskInputs* in) {
  if (sensors->empty()) return;
  sensors->measure(plant, plant->data());
  in->sensed = &sensors->readings();
}

}  // namespace

TickStates recordTickStates(const Config& config, int ticks) {
  Plant plant(config);
  RateController controller = makeRateController(config, plant);
  const Target target(config.target);
  const double dt = config.sim.timestep * config.sim.control_every;
  Matrix6Xd J(6, plant.nzeta());
  Eigen::VectorXd q(plant.armDof());
  DistanceSensors sensors(config, plant);  // a vehicle_altitude / obstacle task's readings, as the run has them
  TickStates s;
  for (int k = 0; k < ticks; ++k) {
    const TargetState ts = target.at(k * dt);
    plant.refreshKinematics();
    plant.jacobian(&J);
    s.q.push_back(plant.armPositions());
    s.target.push_back(ts);
    TaskInputs in = controllerInputs(plant, J, ts, &q);
    sense(&plant, &sensors, &in);
    plant.integrateKinematic(controller.tick(in, dt).zeta, dt);
  }
  return s;
}

TickCost benchmarkTick(const Config& config, const TickStates& states, int repeats) {
  Plant plant(config);
  RateController controller = makeRateController(config, plant);
  const size_t n = states.q.size();
  const double dt = config.sim.timestep * config.sim.control_every;
  // The inputs of every tick, computed once: J, the end-effector pose and q at each state.
  std::vector<Matrix6Xd> Js(n, Matrix6Xd(6, plant.nzeta()));
  std::vector<Eigen::VectorXd> qs(n, Eigen::VectorXd(plant.armDof()));
  std::vector<TaskInputs> ins(n);
  DistanceSensors sensors(config, plant);
  std::vector<std::vector<SensedDistances>> sensed(n);  // measured here: the tick's cost is the controller's
  for (size_t k = 0; k < n; ++k) {
    plant.setArmPositions(states.q[k]);  // + refreshKinematics
    plant.jacobian(&Js[k]);
    ins[k] = controllerInputs(plant, Js[k], states.target[k], &qs[k]);
    sense(&plant, &sensors, &ins[k]);
    if (ins[k].sensed) {
      sensed[k] = *ins[k].sensed;
      ins[k].sensed = &sensed[k];
    }
  }
  Matrix6Xd J(6, plant.nzeta());
  TickCost c;
  c.dof = plant.nzeta();
  const double inf = std::numeric_limits<double>::infinity();
  double controller_us = inf, measured_us = inf, jacobian_us = inf;
  c.kinematics_us = inf;
  const double per = 1e6 / static_cast<double>(n);
  double sink = 0;
  JacobianMeasurer measurer;  // what a logged tick's row costs on log.csv's writer thread
  for (int rep = 0; rep < repeats; ++rep) {
    auto t0 = Clock::now();
    for (size_t k = 0; k < n; ++k) sink += controller.tick(ins[k], dt).zeta[0];
    controller_us = std::min(controller_us, secondsSince(t0) * per);
    t0 = Clock::now();
    for (size_t k = 0; k < n; ++k) {
      controller.tick(ins[k], dt);
      sink += measurer.of(controller.eeJacobian()).sigma_min;
    }
    measured_us = std::min(measured_us, secondsSince(t0) * per);
    t0 = Clock::now();
    for (size_t k = 0; k < n; ++k) {  // at the last state's kinematics: mj_jacSite's cost does not depend on q
      plant.jacobian(&J);
      sink += J(0, 0);
    }
    jacobian_us = std::min(jacobian_us, secondsSince(t0) * per);
    t0 = Clock::now();
    for (size_t k = 0; k < n; ++k) {
      setArmQ(&plant, states.q[k]);
      plant.refreshKinematics();
      sink += plant.data()->site_xpos[0];
    }
    c.kinematics_us = std::min(c.kinematics_us, secondsSince(t0) * per);
  }
  c.tick_us = controller_us + jacobian_us;
  c.logged_tick_us = measured_us + jacobian_us;
  if (sink == 1234.5678) c.tick_us += 0;  // keeps the loops
  return c;
}

Config dhChainConfig(int dof) {
  std::string dh = "[";
  for (int i = 0; i < dof; ++i) {
    const double alpha = i % 2 ? -1.5707963267948966 : 1.5707963267948966;
    dh += std::string(i ? ", " : "") + "{type: revolute, d: " + (i == 0 ? "0.3" : "0") +
          ", a: " + std::to_string(0.9 / dof) + ", alpha: " + std::to_string(alpha) + ", theta: 0}";
  }
  dh += "]";
  std::string q0 = "[";
  for (int i = 0; i < dof; ++i) q0 += std::string(i ? ", " : "") + (i % 3 == 1 ? "0.4" : "-0.2");
  q0 += "]";
  const std::string yaml =
      "model: {dh: " + dh + ", q0: " + q0 +
      "}\n"
      "sim: {mode: kinematic, duration: 10, timestep: 0.002, control_every: 5}\n"
      "task: {space: pose}\n"
      "target: {path: circle, point: [0.40, 0.0, 0.35], radius: 0.12, period: 5, rpy: [3.141592653589793, 0, 0]}\n"
      "controller: {method: dls, damping: 0.02, gain: 4, speed_limit: 3.0}\n";
  return loadConfigString(yaml, "dh" + std::to_string(dof) + ".yaml", ".");
}

KinematicFloor benchmarkKinematicFloor(const Config& config, int ticks, int repeats) {
  KinematicFloor f;
  f.floor_us = f.tick_us = std::numeric_limits<double>::infinity();
  Config c = config;
  c.sim.mode = SimMode::Kinematic;
  c.sim.duration = ticks * c.sim.timestep * c.sim.control_every;
  Plant plant(c);
  std::vector<mjtNum> jacp(3 * static_cast<size_t>(plant.model()->nv)), jacr(jacp.size());
  const mjModel* m = plant.model();
  mjData* d = plant.data();
  for (int rep = 0; rep < repeats; ++rep) {
    auto t0 = Clock::now();
    for (int k = 0; k < ticks; ++k) {
      d->qpos[plant.armQposAddresses()[0]] += 1e-6;  // a new state each tick
      mj_kinematics(m, d);
      mj_comPos(m, d);
      mj_jacSite(m, d, jacp.data(), jacr.data(), plant.siteId());
    }
    f.floor_us = std::min(f.floor_us, secondsSince(t0) / ticks * 1e6);
    // The whole loop (runExperiment, no files), less its set-up (plant + controller).
    t0 = Clock::now();
    {
      Plant p(c);
      RateController rc = makeRateController(c, p);
    }
    const double setup = secondsSince(t0);
    const RunResult r = runExperiment(c, RunOptions{});
    f.tick_us = std::min(f.tick_us, (r.wall_time - setup) / static_cast<double>(r.metrics.ticks) * 1e6);
  }
  return f;
}

}  // namespace vmsim
