#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/bench_page.h"
#include "app/commands.h"
#include "bench/loop_bench.h"
#include "bench/tick_bench.h"
#include "core/config/config.h"
#ifdef VMSIM_HAVE_KDL
#include "bench/kdl_tick_comparison.h"
#endif

namespace vmsim::app {
namespace {

// The default experiment's arm as its DH table (mjcf/arm6.xml is generated from it).
Config arm6DhConfig() {
  const std::string configs = std::filesystem::path(defaultConfigPath()).parent_path().string();
  return loadConfigString(
      "model: {dh: ../mjcf/arm6_dh.yaml, q0: [0, -0.3, -2.0, 0, -0.8, 0]}\n"
      "sim: {duration: 10, timestep: 0.002, control_every: 5}\n"
      "task: {space: pose}\n"
      "target: {path: circle, point: [0.40, 0.0, 0.35], radius: 0.12, period: 5, rpy: [3.141592653589793, 0, 0]}\n"
      "controller: {method: dls, damping: 0.02, gain: 4, speed_limit: 3.0}\n",
      "arm6_dh (vmsim bench)", configs);
}

// The closed loop of one config against bare mj_step, and its controller tick.
void printLoopBench(const std::string& path, const Config& c, int repeats) {
  const LoopBench b = benchmarkLoop(c, repeats);
  const bool dynamic = c.sim.mode == SimMode::Dynamic;
  const char* unit = dynamic ? " physics steps/s" : " control ticks/s";
  std::cout << path << " (" << toString(c.sim.mode) << ", " << toString(c.controller.method) << ", " << b.physics_steps
            << (dynamic ? " physics steps" : " control ticks") << ", same model compiled once, best of " << repeats
            << ")\n"
            << std::setprecision(0) << "  bare mj_step            " << std::setw(10) << b.bare_steps_per_s
            << " physics steps/s";
  if (b.replayed) {
    std::cout << std::setprecision(1) << std::scientific
              << "  (the run's own steps and inputs replayed; final qpos within " << b.replay_deviation << std::fixed
              << std::setprecision(0) << ")";
  }
  const auto loopLine = [&](const char* what, double loop, double ratio, double run, double run_ratio,
                            double setup_ms) {
    std::cout << std::setprecision(0) << "\n  closed loop, " << what << std::setw(10) << loop << unit;
    if (dynamic) std::cout << std::setprecision(2) << "  = " << ratio << " x bare";
    std::cout << std::setprecision(0) << "  (whole run, set-up included: " << run << unit;
    if (dynamic) std::cout << std::setprecision(2) << " = " << run_ratio << " x bare";
    std::cout << std::setprecision(1) << "; set-up " << setup_ms << " ms)";
  };
  std::cout << "\n  (closed loop: from the first tick to the last step, log.csv's last row written)";
  loopLine("no log     ", b.loop_steps_per_s, b.loop_ratio(), b.run_steps_per_s, b.run_ratio(), b.setup_ms);
  loopLine("log.csv every tick ", b.logged_steps_per_s, b.logged_ratio(), b.logged_run_steps_per_s,
           b.logged_run_ratio(), b.logged_setup_ms);
  const TickCost t = benchmarkTick(c, recordTickStates(c, 200), repeats);
  std::cout << std::setprecision(2) << "\n  per tick: controller    " << std::setw(10) << t.tick_us
            << " us (mj_jacSite + error + law + solve + status + limits; + the measures of a logged tick "
            << t.logged_tick_us << " us; kinematics " << t.kinematics_us << " us)\n";
}

void printTickSection(int repeats) {
  std::cout << "controller tick (mj_jacSite + error + law + solve + status + limits; the kinematics, which the\n"
            << "simulation step computes anyway, apart; 'logged': + the measures sigma_min, manipulability, condition\n"
            << "that a logged tick computes), best of " << repeats << ":\n";
#ifdef VMSIM_HAVE_KDL
  const Config arm6 = arm6DhConfig();
  const KdlTickComparison k = compareTickWithKdl(arm6, recordTickStates(arm6, 1000), repeats);
  std::cout << std::setprecision(2) << "  arm6 (DH, pose task, dls): vmsim " << k.vmsim_us << " us (logged "
            << k.vmsim_logged_us << " us), Orocos KDL (FK + diff + ChainIkSolverVel_wdls::CartToJnt + getSigma) "
            << k.kdl_us << " us: KDL / vmsim = " << k.ratio() << "x (logged " << k.loggedRatio() << "x)\n"
            << "    (kinematics mj_kinematics + mj_comPos " << k.vmsim_kinematics_us << " us; KDL's FK alone "
            << k.kdl_fk_us << " us; same Jacobian to " << std::scientific << std::setprecision(1) << k.max_jacobian_diff
            << ", same command to " << k.max_zeta_diff << std::fixed << ")\n";
#else
  std::cout << "  (built without Orocos KDL: no KDL comparison; scripts/install-deps.sh installs liborocos-kdl-dev)\n";
#endif
  std::cout << "  per tick against DOF (DH chains, pose task, dls):\n";
  for (int n : {6, 12, 24, 48}) {
    const Config c = dhChainConfig(n);
    const TickStates states = recordTickStates(c, 500);
    std::cout << std::setprecision(2) << "    " << std::setw(2) << n << " joints: vmsim tick " << std::setw(6);
#ifdef VMSIM_HAVE_KDL
    const KdlTickComparison kc = compareTickWithKdl(c, states, repeats);
    std::cout << kc.vmsim_us << " us (logged " << std::setw(6) << kc.vmsim_logged_us << "), kinematics " << std::setw(6)
              << kc.vmsim_kinematics_us << " us, KDL " << std::setw(7) << kc.kdl_us << " us (" << kc.ratio()
              << "x, logged " << kc.loggedRatio() << "x)\n";
#else
    const TickCost t = benchmarkTick(c, states, repeats);
    std::cout << t.tick_us << " us (logged " << std::setw(6) << t.logged_tick_us << "), kinematics " << std::setw(6)
              << t.kinematics_us << " us\n";
#endif
  }
  const KinematicFloor f = benchmarkKinematicFloor(loadConfigFile(defaultConfigPath()), 5000, repeats);
  std::cout << std::setprecision(2)
            << "  kinematic mode, default experiment: floor (mj_kinematics + mj_comPos + mj_jacSite) " << f.floor_us
            << " us, whole control tick " << f.tick_us << " us (" << f.tick_us / f.floor_us << "x the floor)\n";
}

// `vmsim bench --all`: the table of docs/performance.md, measured; runs shorter than 1 s
// (a check of the table, not of the machine) shorten the sweep and RSS figures too.
ExitCode printBenchPage(int repeats, double seconds) {
  const bool short_runs = seconds < 1;
  const BenchPageOptions o{repeats, seconds, std::max(2, 2 * repeats), short_runs ? 1 : 250, short_runs ? 2.0 : 1000.0};
  const std::vector<BenchRow> rows = measureBenchPage(o, std::filesystem::read_symlink("/proc/self/exe").string());
  std::cout << benchPageMarkdown(rows);
  return kExitOk;
}

}  // namespace

CommandRunner addBenchCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> configs;
    std::vector<std::string> sets;
    double seconds = 0;
    int repeats = 3;
    bool tick = false;
    bool rss = false;
    bool all = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("bench",
                         "Measure the closed loop against bare mj_step on the same model (log off and on), "
                         "the controller tick (--tick: against Orocos KDL, against DOF) and memory (--rss); "
                         "figures in docs/performance.md");
  cmd->add_option("configs", a->configs, "Configs to measure (default: the default experiment)")
      ->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key (as for run)");
  cmd->add_option("--seconds", a->seconds, "Simulated seconds per measurement (default: the config's sim.duration)")
      ->check(CLI::Range(0.01, 100000.0));
  cmd->add_option("--repeat", a->repeats, "Measurements per figure; the best counts")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->add_flag("--tick", a->tick,
                "Also the controller tick: against Orocos KDL, against DOF, against the kinematic floor");
  cmd->add_flag("--rss", a->rss, "Also the peak RSS of a 10 s and a 1000 s run of the first config (log on)");
  cmd->add_flag("--all", a->all,
                "Every figure of docs/performance.md's table, printed as that table (Markdown); with --repeat 10 "
                "--seconds 20 a few minutes");
  return [a] {
    return guarded("bench", [a] {
      if (a->all) return printBenchPage(a->repeats, a->seconds > 0 ? a->seconds : 20);
      std::vector<std::string> configs = a->configs;
      if (configs.empty()) configs.push_back(defaultConfigPath());
      std::cout << std::fixed;
      for (const std::string& path : configs) {
        Config c = loadConfigFile(path, a->sets);
        if (a->seconds > 0) c.sim.duration = a->seconds;
        printLoopBench(path, c, a->repeats);
      }
      if (a->tick) printTickSection(a->repeats);
      if (a->rss) {
        const Config c = loadConfigFile(configs.front(), a->sets);
        const long short_run = runPeakRssKib(c, 10), long_run = runPeakRssKib(c, 1000);
        std::cout << std::setprecision(1) << "peak RSS, " << configs.front() << " with log.csv: 10 s run "
                  << static_cast<double>(short_run) / 1024.0 << " MiB, 1000 s run "
                  << static_cast<double>(long_run) / 1024.0 << " MiB\n";
      }
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
