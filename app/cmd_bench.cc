#include <iomanip>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/config.h"
#include "bench/run_bench.h"

namespace vmsim::app {

CommandRunner addBenchCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> configs;
    std::vector<std::string> sets;
    double seconds = 2.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure closed-loop control ticks/s against bare mj_step steps/s, and the per-tick "
                                              "controller cost (Jacobian + solve)");
  cmd->add_option("configs", a->configs, "Configs to measure (default: the default experiment)")->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key (as for run)");
  cmd->add_option("--seconds", a->seconds, "Minimum wall time per measurement")->capture_default_str()->check(CLI::Range(0.01, 600.0));
  return [a] {
    return guarded("bench", [a] {
      std::vector<std::string> configs = a->configs;
      if (configs.empty()) configs.push_back(defaultConfigPath());
      std::cout << std::fixed;
      for (const std::string& path : configs) {
        const Config c = loadConfigFile(path, a->sets);
        const BenchFigures f = benchmarkConfig(c, a->seconds);
        std::cout << path << " (" << toString(c.sim.mode) << ", " << toString(c.controller.method) << ", control every "
                  << f.control_every << " steps)\n"
                  << std::setprecision(0) << "  bare mj_step           " << std::setw(10) << f.bare_steps_per_s << " steps/s\n"
                  << "  closed loop            " << std::setw(10) << f.loop_ticks_per_s << " control ticks/s  ("
                  << std::setprecision(1) << f.loop_sim_speed << " x real time)\n"
                  << std::setprecision(2) << "  per tick: Jacobian     " << std::setw(10) << f.jacobian_us << " us\n"
                  << "  per tick: controller   " << std::setw(10) << f.controller_us << " us (error + law + solve + limits)\n";
      }
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
