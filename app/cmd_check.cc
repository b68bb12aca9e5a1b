#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/config.h"
#include "core/rate_controller.h"
#include "sim/plant.h"

namespace vmsim::app {

CommandRunner addCheckCommand(CLI::App& app) {
  struct Args {
    std::string config;
    std::vector<std::string> sets;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a config (keys, types, ranges, model, site, joints) without running it");
  cmd->add_option("config", a->config, "Experiment config (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", a->sets, "Override a config key (as for run)");
  return [a] {
    return guarded("check", [a] {
      const Config c = loadConfigFile(a->config, a->sets);
      const Plant plant(c);  // loads the model, resolves site and joints
      RateControllerSettings s;
      s.task = c.task;
      s.method = c.controller.method;
      s.solver = c.controller.solver;
      s.gain = Eigen::Map<const Eigen::VectorXd>(c.controller.gain.data(), static_cast<Eigen::Index>(c.controller.gain.size()));
      s.speed_limit = Eigen::Map<const Eigen::VectorXd>(c.controller.speed_limit.data(),
                                                        static_cast<Eigen::Index>(c.controller.speed_limit.size()));
      try {
        RateController check(s, plant.nzeta());
      } catch (const std::invalid_argument& e) {
        throw ConfigError(c.source + ": " + e.what());
      }
      std::cout << a->config << ": ok (" << plant.nzeta() << " DOFs, site '" << c.model.site << "', "
                << toString(c.sim.mode) << " mode, " << c.controller.method << ")\n";
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
