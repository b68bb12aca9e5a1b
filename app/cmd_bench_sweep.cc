#include <iomanip>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "bench/sweep_bench.h"

namespace vmsim::app {

CommandRunner addBenchSweepCommand(CLI::App& app) {
  struct Args {
    std::string sweep;
    std::vector<int> jobs{1, 2};
    std::vector<std::string> sets;
    int repeat = 1;
    bool no_model_cache = false;
    bool logs = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench-sweep",
                                     "Measure sweep throughput (runs/s) on 1, 2, ... worker threads and "
                                     "memory per run; writes no files unless --logs (figures in docs/sweep.md)");
  cmd->add_option("sweep", a->sweep, "Sweep file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--jobs", a->jobs, "Thread counts to measure, in order")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  addSetOption(cmd, &a->sets, "Override a config key for every run (as for sweep)");
  cmd->add_option("--repeat", a->repeat, "Run the sweep's runs this many times per measurement")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--no-model-cache", a->no_model_cache,
                "Compile the model in every run (the sweep shares one compiled model per distinct model)");
  cmd->add_flag("--logs", a->logs,
                "Each run writes its log.csv and summary.json (every tick), as vmsim sweep --keep-logs does, "
                "into a temporary directory removed afterwards");
  return [a] {
    return guarded("bench-sweep", [a] {
      const SweepSpec spec = loadSweepFile(a->sweep, a->sets);
      const TemporaryRunsDir dir(a->logs);
      const SweepBenchFigures f = benchmarkSweep(spec, a->jobs, a->repeat, !a->no_model_cache, dir.path);
      std::cout << a->sweep << ": " << f.runs_in_sweep << " runs x " << a->repeat
                << (a->no_model_cache ? ", model compiled per run" : ", each model compiled once")
                << (a->logs ? ", log.csv + summary.json per run" : ", no files") << "\n"
                << std::fixed;
      std::cout << "  jobs   runs    wall [s]    runs/s   control ticks/s   speed-up  efficiency  peak RSS [MiB]\n";
      for (const SweepBenchPoint& p : f.points) {
        std::cout << "  " << std::setw(4) << p.jobs << std::setw(7) << p.runs << std::setprecision(3) << std::setw(12)
                  << p.wall_s << std::setprecision(1) << std::setw(10) << p.runs_per_s << std::setprecision(0)
                  << std::setw(18) << p.ticks_per_s << std::setprecision(2) << std::setw(11) << p.speedup
                  << std::setw(12) << p.efficiency << std::setprecision(1) << std::setw(16)
                  << static_cast<double>(p.peak_rss_kib) / 1024.0 << "\n";
      }
      std::cout << std::setprecision(1) << "  memory: MuJoCo model + data "
                << static_cast<double>(f.model_bytes_per_run) / 1024.0 << " KiB per run; RSS before the runs "
                << static_cast<double>(f.rss_before_kib) / 1024.0 << " MiB\n";
      if (f.points.size() >= 1) {
        std::cout << "  peak RSS growth over the loaded configs: ";
        for (const SweepBenchPoint& p : f.points) {
          std::cout << p.jobs << " jobs " << static_cast<double>(p.peak_rss_kib - f.rss_before_kib) / 1024.0
                    << " MiB  ";
        }
        std::cout << "\n";
      }
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
