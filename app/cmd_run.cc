#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/interrupt_guard.h"
#include "app/render_args.h"
#include "app/run_report.h"
#include "core/config/config.h"
#include "core/io/output_lock.h"
#include "sim/experiment.h"

namespace vmsim::app {

CommandRunner addRunCommand(CLI::App& app) {
  struct Args {
    std::string config;
    std::vector<std::string> sets;
    std::string out = "out/run";
    bool quiet = false;
    bool plots = false;
    bool allow_large = false;
    bool log_y = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run an experiment: writes OUT/log.csv (one row per control tick) and OUT/summary.json");
  cmd->add_option("config", a->config, "Experiment config (YAML); default: the shipped default experiment")
      ->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key, e.g. --set controller.gain=10 (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  addAllowLargeFlag(cmd, &a->allow_large);
  addPlotOptions(cmd, &a->plots, &a->log_y);
  return [a] {
    return guarded("run", [a] {
      const std::string path = a->config.empty() ? defaultConfigPath() : a->config;
      const Config config = loadConfigFile(path, a->sets);
      ModelCache models;                              // the model preflight compiled is the run's: compiled once
      preflightRun(config, a->allow_large, &models);  // bad input writes nothing, not even --out
      const OutputLock lock(a->out);                  // a second vmsim on the same --out is refused (exit 2)
      RunOptions options;
      options.models = &models;
      options.out_dir = a->out;
      options.allow_large = a->allow_large;
      InterruptGuard interrupt("\nvmsim run: interrupted; writing the ticks so far (Ctrl-C again to abort)\n");
      options.cancel = interrupt.flag();
      const RunResult r = runExperiment(config, options);
      const std::string plots = a->plots ? writePlotsFor(a->out, a->log_y) : "";
      if (!a->quiet || r.status != RunStatus::Ok) {
        printRunReport(std::cout, config, r, a->out);
        if (a->plots) std::cout << "  plots: " << plots << "\n";
      }
      if (r.status == RunStatus::Cancelled) return static_cast<int>(kExitInterrupted);
      if (interrupt.interrupted()) {  // after the last tick: the outputs are whole, the signal is not dropped
        std::cerr << "vmsim run: interrupted after the run had finished; the outputs are whole\n";
        return static_cast<int>(kExitInterrupted);
      }
      return static_cast<int>(r.status == RunStatus::Ok ? kExitOk : kExitRunFailed);
    });
  };
}

}  // namespace vmsim::app
