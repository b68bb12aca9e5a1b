#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/config/config.h"
#include "core/config/run_size.h"
#include "sim/controller_setup.h"
#include "sim/log/run_log.h"
#include "sim/model/drive_plan.h"
#include "sim/plant.h"

namespace vmsim::app {

void preflightRun(const Config& c, bool allow_large, ModelCache* models,
                  const std::function<void(const Plant&)>& report) {
  const Plant plant(c, models ? models->get(c).get() : nullptr, models);  // loads the model, resolves site and joints
  const RateController controller = makeRateController(c, plant);         // gains, weights and limits against zeta
  checkRunSize(c, logColumnCount(plant, &controller), allow_large);
  if (report) report(plant);
}

namespace {

// What check prints for a config that passed: the DOFs, the end effector, the model's notes.
void printChecked(const std::string& path, const Config& c, const Plant& plant) {
  std::cout << path << ": ok (" << plant.nzeta() << " DOFs, end effector " << plant.endEffectorSpec().describe() << ", "
            << toString(c.sim.mode) << " mode, " << toString(c.controller.method) << ")\n";
  for (const std::string& w : plant.modelWarnings()) std::cout << "  warning: model_rewrite: " << w << "\n";
  if (const DrivePlan* plan = plant.drivePlan()) {
    for (const std::string& w : plan->warnings) std::cout << "  warning: drive: " << w << "\n";
  }
}

}  // namespace

CommandRunner addCheckCommand(CLI::App& app) {
  struct Args {
    std::string config;
    std::vector<std::string> sets;
    bool allow_large = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("check", "Validate a config (keys, types, ranges, model, site, joints) without running it");
  cmd->add_option("config", a->config, "Experiment config (YAML)")->required()->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key (as for run)");
  addAllowLargeFlag(cmd, &a->allow_large);
  return [a] {
    return guarded("check", [a] {
      const Config c = loadConfigFile(a->config, a->sets);
      preflightRun(c, a->allow_large, nullptr, [&](const Plant& plant) { printChecked(a->config, c, plant); });
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
