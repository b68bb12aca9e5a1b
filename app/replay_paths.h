// What vmsim replay and export read and write, so that neither writes over its own inputs or a
// run's outputs: the run directory they read is locked as a run locks its --out (a render that
// is still writing it would mix a new config with an old log), and every path they write is
// checked against the files they read and the names vmsim writes into its directories.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/io/output_lock.h"

namespace vmsim::app {

// The OutputLock on `run_dir` while it is read (ConfigError, exit 2, when a run, render or
// another replay holds it); none where no lock file can be made in it (a read-only directory:
// no vmsim can be writing it either).
std::unique_ptr<OutputLock> lockRunDirForReading(const std::string& run_dir);

// The files a replay or export of `run_dir` reads: its config.effective.yaml, log.csv,
// summary.json and lock file, and the model file (or DH table) the config names.
std::vector<std::string> replayInputs(const std::string& run_dir, const Config& config);

// The names vmsim writes into a run or sweep directory (log.csv, summary.json,
// config.effective.yaml, video.mp4, the lock and marker files, the sweep tables, the plots,
// frames/frame_NNNNNN.png): true for `path` when its file name is one of them.
bool isVmsimOutputName(const std::string& path);

// Throws ConfigError "OPTION PATH: ..." when writing `path` would replace one of `inputs`
// (the same file, through links too), when it is a directory, or when it has the name of a
// file vmsim writes into its directories (isVmsimOutputName).
void checkOutputPath(const std::string& option, const std::string& path, const std::vector<std::string>& inputs);

// Throws ConfigError when `out` is not `run_dir` but holds a run's outputs (log.csv,
// summary.json or config.effective.yaml): a replay there would put this run's video beside
// another run's log.
void checkReplayOut(const std::string& out, const std::string& run_dir);

// True when a and b name the same directory (after links; lexically when one does not exist).
bool sameDirectory(const std::string& a, const std::string& b);

}  // namespace vmsim::app
