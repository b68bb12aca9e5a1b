// Whether a run directory's log.csv is the log of its config.effective.yaml (and its
// summary.json): vmsim replay and export read the config for the model and the duration and
// the log for the states, so a log of another run would be rendered or exported as if it were
// this config's, silently wrong (a 3600 s config beside a 0.2 s log: 108000 frames of the
// last state). Every mismatch is bad input, a ConfigError naming the log's file:line, what
// the config implies there and the key that implies it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "sim/log/run_log.h"
#include "sim/log/summary_file.h"

namespace vmsim {

// The most bytes log.csv can have for a run of `config` with these columns (header
// included): the run-size estimate of core/config/run_size.h.
std::uintmax_t maxLogBytes(const Config& config, const std::vector<std::string>& columns);

// Throws ConfigError when the file at `log_path` is larger than maxLogBytes (checked before
// it is read: a huge log of another run is not read at all).
void checkLogFileSize(const std::string& log_path, const Config& config, const std::vector<std::string>& columns);

// Throws ConfigError unless `log` is what a run of `config` writes:
//  - its columns are `columns` (the run's, in any order), each once;
//  - row r is at t = r * output.log_every * sim.timestep * sim.control_every;
//  - it has no more rows than sim.duration gives, all of them when the run ended ok
//    (summary.json's status, or no summary.json), and as many as summary.json's
//    control_ticks give.
void checkLogMatchesConfig(const CsvLog& log, const std::vector<std::string>& columns, const Config& config,
                           const SummaryFile& summary, const std::string& summary_path);

}  // namespace vmsim
