#include "app/bench_page.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <mujoco/mujoco.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/commands.h"
#include "bench/loop_bench.h"
#include "bench/sweep_bench.h"
#include "bench/tick_bench.h"
#include "core/config/config.h"
#include "sweep/sweep_spec.h"
#ifdef VMSIM_HAVE_KDL
#include "bench/kdl_tick_comparison.h"
#endif

extern char** environ;

namespace vmsim::app {
namespace {

using Clock = std::chrono::steady_clock;

// The dynamic configs of the closed-loop rows, each with the overrides that make it dynamic.
const std::vector<std::pair<std::string, std::string>> kDynamicConfigs = {{"arm6_dynamic", ""},
                                                                          {"uvms_dynamic", ""},
                                                                          {"wheeled_dynamic", ""},
                                                                          {"panda_dynamic", ""},
                                                                          {"ur5e_dynamic", ""},
                                                                          {"arm7_joint_limits", "sim.mode=dynamic"},
                                                                          {"uvms_task_priority", "sim.mode=dynamic"},
                                                                          {"uvms_seabed", "sim.mode=dynamic"},
                                                                          {"arm7_obstacle", "sim.mode=dynamic"},
                                                                          {"rov8_circle", ""},
                                                                          {"rov8_station_current", ""},
                                                                          {"auv5_circle", ""}};
const std::vector<std::string> kKinematicConfigs = {"default", "arm7_joint_limits"};
const std::vector<int> kDofs = {6, 12, 24, 48};

std::string configsDir() { return std::filesystem::path(defaultConfigPath()).parent_path().string(); }

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << v;
  return out.str();
}

Config shipped(const std::string& name, const std::string& set, double seconds) {
  std::vector<std::string> sets;
  if (!set.empty()) sets.push_back(set);
  Config c = loadConfigFile(configsDir() + "/" + name + ".yaml", sets);
  c.sim.duration = seconds;
  return c;
}

std::string closedLoopFigure(const std::string& name, const std::string& set) {
  return "closed loop / bare mj_step, " + name + (set.empty() ? "" : " (" + set + ")") +
         ": log.csv every tick; no log (bare physics steps/s)";
}

std::string kinematicFigure(const std::string& name) {
  return "kinematic loop per tick, " + name + ": log.csv every tick p50 / p95; no log p50 / p95 (x the floor)";
}

const char* kMachine = "machine";
const char* kTick = "controller tick, 6-joint DH chain (pose, dls): vmsim; + its kinematics; Orocos KDL (KDL / vmsim)";
const char* kDof = "controller tick against DOF (DH chains of 6, 12, 24, 48 joints): vmsim; KDL";
const char* kStartup =
    "start-up, p50 of fresh processes: vmsim --help; vmsim check configs/default.yaml; "
    "a bare C++ program's mj_loadXML + mj_makeData of its model (check / bare)";
const char* kSweep =
    "sweep throughput, tracking_gain.yaml, 0.5 s runs: no files, 1 thread; 2 threads; each run's files (log.csv, "
    "summary.json, config.effective.yaml), 1 thread (share of no files)";
const char* kRss = "peak RSS, arm6_dynamic with log.csv: 10 s run; long run";
const char* kRender =
    "render fps, default model, 640x480 with shadows and 4x MSAA: bare mjr_render; vmsim's "
    "renderer; + MP4 encoding";

std::string machine() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads, MuJoCo " +
         mj_versionString();
}

BenchRow closedLoopRow(const std::string& name, const std::string& set, const BenchPageOptions& o) {
  const LoopBench b = benchmarkLoop(shipped(name, set, o.seconds), o.repeats);
  return {
      closedLoopFigure(name, set),
      "`vmsim bench configs/" + name + ".yaml" + (set.empty() ? "" : " --set " + set) + "`",
      fixed(b.logged_ratio(), 2) + "; " + fixed(b.loop_ratio(), 2) + " (" + fixed(b.bare_steps_per_s / 1e3, 0) + "k)"};
}

BenchRow kinematicRow(const std::string& name, const BenchPageOptions& o) {
  const Config c = shipped(name, "", o.seconds);
  const LoopBench b = benchmarkLoop(c, o.repeats);
  const KinematicFloor f = benchmarkKinematicFloor(c, 5000, o.repeats);
  const double ticks = static_cast<double>(b.physics_steps);
  const auto us = [&](const std::vector<double>& s, double q) { return 1e6 * quantile(s, q) / ticks; };
  const double logged50 = us(b.logged_loop_seconds, 0.5), plain50 = us(b.loop_seconds, 0.5);
  return {kinematicFigure(name), "`vmsim bench configs/" + name + ".yaml --tick`",
          fixed(logged50, 2) + " / " + fixed(us(b.logged_loop_seconds, 0.95), 2) + " us (" +
              fixed(logged50 / f.floor_us, 2) + "x); " + fixed(plain50, 2) + " / " +
              fixed(us(b.loop_seconds, 0.95), 2) + " us (" + fixed(plain50 / f.floor_us, 2) + "x); floor " +
              fixed(f.floor_us, 2) + " us"};
}

// The controller tick rows: against KDL on arm6, and against DOF.
std::vector<BenchRow> tickRows(const BenchPageOptions& o) {
  const std::string cmd = "`vmsim bench --tick`";
#ifdef VMSIM_HAVE_KDL
  const Config arm6 = dhChainConfig(6);
  const KdlTickComparison k = compareTickWithKdl(arm6, recordTickStates(arm6, 1000), o.repeats);
  BenchRow tick{kTick, cmd,
                fixed(k.vmsim_us, 2) + " us; " + fixed(k.vmsim_us + k.vmsim_kinematics_us, 2) + " us; " +
                    fixed(k.kdl_us, 2) + " us (" + fixed(k.ratio(), 1) + "x; with kinematics " +
                    fixed(k.kdl_us / (k.vmsim_us + k.vmsim_kinematics_us), 1) + "x)"};
  std::string dof;
  for (int n : kDofs) {
    const Config c = dhChainConfig(n);
    const KdlTickComparison kc = compareTickWithKdl(c, recordTickStates(c, 500), o.repeats);
    dof += (dof.empty() ? "" : ", ") + std::to_string(n) + ": " + fixed(kc.vmsim_us, 2) + " / " + fixed(kc.kdl_us, 1);
  }
  return {tick, {kDof, cmd, dof + " us"}};
#else
  std::string dof;
  for (int n : kDofs) {
    const Config c = dhChainConfig(n);
    dof += (dof.empty() ? "" : ", ") + std::to_string(n) + ": " +
           fixed(benchmarkTick(c, recordTickStates(c, 500), o.repeats).tick_us, 2);
  }
  return {{kTick, cmd, "built without Orocos KDL (scripts/install-deps.sh installs it)"}, {kDof, cmd, dof + " us"}};
#endif
}

// Wall seconds of one fresh process of `self` with `args`, its output discarded.
double spawnSeconds(const std::string& self, const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(self.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (failed || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("vmsim bench --all: " + self + " " + args.front() + " did not run");
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The start-up figures against a bare C++ program that loads the same model with MuJoCo
// (vmsim_bare_load, beside the vmsim binary in bench/), each a fresh process.
BenchRow startupRow(const BenchPageOptions& o, const std::string& self) {
  const std::string bare_tool = (std::filesystem::path(self).parent_path() / "bench" / "vmsim_bare_load").string();
  const std::string model = configsDir() + "/../mjcf/arm6.xml";
  const bool have_bare = std::filesystem::exists(bare_tool);
  std::vector<double> help, check, bare;
  for (int i = 0; i < o.startup_runs; ++i) {
    help.push_back(spawnSeconds(self, {"--help"}));
    check.push_back(spawnSeconds(self, {"check", defaultConfigPath()}));
    if (have_bare) bare.push_back(spawnSeconds(bare_tool, {model}));
  }
  const double c50 = quantile(check, 0.5), h50 = quantile(help, 0.5), b50 = quantile(bare, 0.5);
  const std::string tail = have_bare ? fixed(1e3 * b50, 1) + " ms (check / bare = " + fixed(c50 / b50, 2) + "x)"
                                     : std::string("vmsim_bare_load not built");
  return {kStartup,
          "`time vmsim --help`, `time vmsim check configs/default.yaml`, `time vmsim_bare_load mjcf/arm6.xml`",
          fixed(1e3 * h50, 1) + " ms; " + fixed(1e3 * c50, 1) + " ms; " + tail};
}

BenchRow sweepRow(const BenchPageOptions& o) {
  const SweepSpec spec = loadSweepFile(configsDir() + "/sweeps/tracking_gain.yaml", {"sim.duration=0.5"});
  const SweepBenchFigures f = benchmarkSweep(spec, {1, 2}, o.sweep_repeat);
  const TemporaryRunsDir dir(true);
  const SweepBenchFigures logged = benchmarkSweep(spec, {1}, o.sweep_repeat, true, dir.path);
  const double one = f.points.at(0).runs_per_s, with_files = logged.points.at(0).runs_per_s;
  const std::string command = "vmsim bench-sweep configs/sweeps/tracking_gain.yaml --repeat " +
                              std::to_string(o.sweep_repeat) + " --set sim.duration=0.5";
  return {kSweep, "`" + command + "`, `" + command + " --jobs 1 --logs`",
          fixed(one, 0) + "; " + fixed(f.points.at(1).runs_per_s, 0) + "; " + fixed(with_files, 0) + " runs/s (" +
              fixed(100.0 * with_files / one, 0) + "%; " + std::to_string(f.points.at(0).runs) + " runs)"};
}

BenchRow rssRow(const BenchPageOptions& o) {
  const Config c = shipped("arm6_dynamic", "", 10);
  const double short_run = static_cast<double>(runPeakRssKib(c, 10)) / 1024.0;
  const double long_run = static_cast<double>(runPeakRssKib(c, o.rss_long_s)) / 1024.0;
  return {kRss, "`vmsim bench --rss configs/arm6_dynamic.yaml`",
          fixed(short_run, 1) + " MiB; " + fixed(long_run, 1) + " MiB (" + fixed(o.rss_long_s, 0) + " s)"};
}

// The first case of vmsim_render_bench (beside the vmsim binary, bench/): 640x480, shadows.
BenchRow renderRow(const BenchPageOptions& o, const std::string& self) {
  const std::string tool = (std::filesystem::path(self).parent_path() / "bench" / "vmsim_render_bench").string();
  const std::string frames = std::to_string(o.seconds < 1 ? 5 : 90), reps = std::to_string(o.seconds < 1 ? 1 : 3);
  BenchRow row{kRender, "`./build/bench/vmsim_render_bench --frames " + frames + " --reps " + reps + "`",
               "vmsim_render_bench not built"};
  if (!std::filesystem::exists(tool)) return row;
  FILE* p = popen((tool + " --frames " + frames + " --reps " + reps + " 2>/dev/null").c_str(), "r");
  if (!p) return row;
  char line[512];
  double bare = 0, renderer = 0, video = 0;
  while (bare == 0 && std::fgets(line, sizeof line, p)) {  // "640x480 QUALITY BARE RENDERER VIDEO"
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.size() < 4 || w[0].find('x') == std::string::npos ||
        w[0].find_first_not_of("0123456789x") != std::string::npos)
      continue;
    const size_t n = w.size();
    try {
      bare = std::stod(w[n - 3]), renderer = std::stod(w[n - 2]), video = std::stod(w[n - 1]);
    } catch (const std::exception&) {
      bare = 0;
    }
  }
  pclose(p);
  if (bare > 0) row.value = fixed(bare, 1) + "; " + fixed(renderer, 1) + "; " + fixed(video, 1) + " fps";
  return row;
}

}  // namespace

std::vector<std::string> benchPageFigures() {
  std::vector<std::string> names{kMachine};
  for (const auto& [name, set] : kDynamicConfigs) names.push_back(closedLoopFigure(name, set));
  for (const std::string& name : kKinematicConfigs) names.push_back(kinematicFigure(name));
  for (const char* n : {kTick, kDof, kStartup, kSweep, kRss, kRender}) names.emplace_back(n);
  return names;
}

std::vector<BenchRow> measureBenchPage(const BenchPageOptions& o, const std::string& self) {
  // First: a child forked later would start from this process's grown heap (its peak RSS
  // counts the parent's pages it shares).
  BenchRow rss = rssRow(o);
  std::vector<BenchRow> rows{{kMachine, "`lscpu`", machine()}};
  for (const auto& [name, set] : kDynamicConfigs) rows.push_back(closedLoopRow(name, set, o));
  for (const std::string& name : kKinematicConfigs) rows.push_back(kinematicRow(name, o));
  for (BenchRow& r : tickRows(o)) rows.push_back(std::move(r));
  rows.push_back(startupRow(o, self));
  rows.push_back(sweepRow(o));
  rows.push_back(std::move(rss));
  rows.push_back(renderRow(o, self));
  return rows;
}

std::string benchPageMarkdown(const std::vector<BenchRow>& rows) {
  std::string out = "| figure | command | value |\n|---|---|---|\n";
  for (const BenchRow& r : rows) out += "| " + r.figure + " | " + r.command + " | " + r.value + " |\n";
  return out;
}

}  // namespace vmsim::app
