// A sweep file: a base config plus overrides, expanded to a deterministic list of runs.
//
//   base: ../default.yaml            # required; relative to the sweep file
//   name: tracking_gain              # optional; default: the file's stem
//   set: {sim.duration: 6}           # optional; overrides for every run
//   runs:                            # optional; an explicit list of variants
//     - {label: "dls 0.05", set: {controller.method: dls, controller.damping: 0.05}}
//   grid:                            # optional; the cartesian product of the lists
//     controller.gain: [1, 10]
//     controller.feedforward: [true, false]
//   rank_by: rms_position_error_m    # optional; a metric of the sweep (checkRankBy)
//
// Runs = runs x grid: for each entry of `runs` (in order; one unnamed entry if absent), every
// grid combination with the first grid key varying slowest and the last fastest. Each run is
// loadConfigFile(base, overrides) with overrides = set, then the run's set, then its grid values:
// the same validation and pipeline as `vmsim run --set`. Keys may be dotted or nested maps.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config.h"

namespace vmsim {

struct SweepOverride {
  std::string key;     // dotted config key, e.g. "controller.gain"
  std::string value;   // YAML flow text, e.g. "10", "[0.4, 0, 0.4]"
  std::string origin;  // "sweeps/a.yaml:12:20" or "--set k=v", for error messages
  std::string assignment() const { return key + "=" + value; }
};

struct SweepRun {
  std::size_t index = 0;                 // position in the expansion, 0-based
  std::string label;                     // legend and report label, e.g. "gain=1, feedforward=true"
  std::vector<SweepOverride> overrides;  // common, then the run's set, then its grid values
};

struct SweepSpec {
  std::string path;                      // the sweep file as given
  std::string name;                      // isPlainSweepName(): names the directory out/sweeps/<name>
  std::string base_written;              // `base:` as written in the file (reports)
  std::string base_path;                 // resolved against the sweep file's directory
  std::vector<SweepOverride> common;     // `set:` and the command line's --set, for every run
  std::vector<std::string> varied_keys;  // keys that differ between runs: results.csv columns
  std::vector<SweepRun> runs;
  std::string rank_by = "rms_position_error_m";
  std::string rank_by_where;  // "sweeps/a.yaml:12:10" where rank_by is given; "" = the default
  std::string fingerprint;    // 16 hex digits over base text, runs and rank_by
};

// A sweep's name is a directory name, never a path: 1..100 of [A-Za-z0-9_.+-], not starting
// with '.' or '-' (so not "..", an absolute path or a hidden file). kSweepNameRule says so.
bool isPlainSweepName(const std::string& name);
extern const char* const kSweepNameRule;

// Parses and expands a sweep file. `extra` ("key=value") are added to every run (after `set:`);
// they may not name a varied key. Throws ConfigError naming file:line:column and the key.
// Key names are checked against the config schema here; values when the configs are loaded.
SweepSpec loadSweepFile(const std::string& path, const std::vector<std::string>& extra = {});
SweepSpec parseSweepString(const std::string& text, const std::string& source_name, const std::string& base_dir,
                           const std::vector<std::string>& extra = {});

// Throws ConfigError naming the file, line and column of rank_by, the key and the value unless
// spec.rank_by is one of `metrics` (the sweep's: sweepMetrics() and its run metrics), listing them.
void checkRankBy(const SweepSpec& spec, const std::vector<std::string>& metrics);

// The run's typed config: loadConfigFile(spec.base_path, overrides). A ConfigError caused by an
// override is re-thrown naming the sweep file's line (or the --set) and the run.
Config loadSweepRunConfig(const SweepSpec& spec, const SweepRun& run);

// The effective value of `key` in a loaded config as YAML flow text (the schema default when
// the tree does not set it), e.g. "10", "true", "[0.4, 0, 0.4]".
std::string configValueText(const Config& config, const std::string& key);

// A deterministic subset of the runs for one machine: run i belongs to shard i mod count.
struct Shard {
  int index = 0;  // 0 .. count-1
  int count = 1;
  bool contains(std::size_t run) const { return static_cast<int>(run % static_cast<std::size_t>(count)) == index; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// Parses "I/N" (0 <= I < N); throws ConfigError("--shard ...: ...").
Shard parseShard(const std::string& text);

}  // namespace vmsim
