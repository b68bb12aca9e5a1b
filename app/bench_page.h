// `vmsim bench --all`: every figure of docs/performance.md's table measured in one command and
// printed as that table (Markdown): the machine, the dynamic closed loop against bare mj_step
// on every shipped dynamic config (with and without log.csv), the kinematic loop per tick
// (p50 / p95 over the repeats) against its floor, the controller tick against Orocos KDL and
// against DOF, start-up, sweep throughput and peak RSS. Measured, never asserted in tests.
#pragma once

#include <string>
#include <vector>

namespace vmsim::app {

struct BenchRow {
  std::string figure;   // what is measured (the table's first column; a test checks every one)
  std::string command;  // the command that measures it alone
  std::string value;
};

struct BenchPageOptions {
  int repeats = 10;        // measurements per figure (percentiles over them)
  double seconds = 20;     // simulated seconds per loop measurement
  int startup_runs = 20;   // spawns per start-up figure
  int sweep_repeat = 250;  // tracking_gain.yaml x this many for the sweep figure
  double rss_long_s = 1000;
};

// The rows, in the table's order. `self`: the vmsim binary (spawned for the start-up figures).
std::vector<BenchRow> measureBenchPage(const BenchPageOptions& options, const std::string& self);

// The names of the rows measureBenchPage returns, in order (without measuring).
std::vector<std::string> benchPageFigures();

std::string benchPageMarkdown(const std::vector<BenchRow>& rows);

}  // namespace vmsim::app
