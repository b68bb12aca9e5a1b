// `vmsim merge`: the output directories of sweep shards (--shard I/N) combined into the
// results of the whole sweep. The merged table and description are built exactly as the
// unsharded sweep builds them, so results.csv, report.md and sweep.json are byte-identical.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sweep/sweep_results.h"

namespace vmsim {

struct SweepMerge {
  SweepTable table;
  SweepInfo info;                    // shard "0/1": the merged result stands for the whole sweep
  std::vector<std::size_t> missing;  // run indices no directory recorded
  std::size_t cancelled = 0;         // rows with status "cancelled"
  std::size_t failed = 0;            // rows with status "failed" (their outputs were not written)
};

// Reads <dir>/sweep.json and <dir>/results.csv of each directory. Throws ConfigError when the
// directories hold different sweeps (fingerprint), std::runtime_error on unreadable files or
// runs recorded differently in two directories.
SweepMerge mergeSweepDirs(const std::vector<std::string>& dirs);

}  // namespace vmsim
