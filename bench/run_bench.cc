#include "bench/run_bench.h"

#include <chrono>

#include "core/rate_controller.h"
#include "core/target.h"
#include "sim/controller_setup.h"
#include "sim/experiment.h"
#include "sim/plant.h"

namespace vmsim {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

BenchFigures benchmarkConfig(const Config& config, double min_seconds) {
  BenchFigures f;
  f.control_every = config.sim.control_every;
  {  // bare mj_step on the same model and initial state
    Plant plant(config);
    long steps = 0;
    const auto t0 = Clock::now();
    double el = 0;
    while ((el = since(t0)) < min_seconds) {
      for (int i = 0; i < 1000; ++i) mj_step(plant.model(), plant.data());
      steps += 1000;
    }
    f.bare_steps_per_s = static_cast<double>(steps) / el;
  }
  {  // the closed loop, repeated until min_seconds have passed
    long ticks = 0;
    double sim = 0;
    const auto t0 = Clock::now();
    double el = 0;
    while ((el = since(t0)) < min_seconds || ticks == 0) {
      const RunResult r = runExperiment(config, RunOptions{});
      ticks += r.metrics.ticks;
      sim += r.sim_time;
    }
    f.loop_ticks = ticks;
    f.loop_ticks_per_s = static_cast<double>(ticks) / el;
    f.loop_sim_speed = sim / el;
  }
  {  // per-tick controller cost
    Plant plant(config);
    const Target target(config.target);
    RateController controller = makeRateController(config, plant);
    Matrix6Xd J(6, plant.nzeta());
    const TargetState ts = target.at(0.3);
    Eigen::VectorXd q_arm;
    plant.jacobian(&J);
    const TaskInputs in = controllerInputs(plant, J, ts, &q_arm);
    const double dt = config.sim.timestep * config.sim.control_every;
    const int n = 20000;
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) plant.jacobian(&J);
    f.jacobian_us = since(t0) / n * 1e6;
    double sink = 0;
    t0 = Clock::now();
    for (int i = 0; i < n; ++i) sink += controller.tick(in, dt).zeta[0];
    f.controller_us = since(t0) / n * 1e6;
    if (sink == 12345.678) f.controller_us += 0;  // keep the loop from being optimised away
  }
  return f;
}

}  // namespace vmsim
