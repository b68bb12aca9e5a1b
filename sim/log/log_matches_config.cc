#include "sim/log/log_matches_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/config/config_error.h"
#include "core/config/run_size.h"
#include "core/io/number_format.h"

namespace vmsim {
namespace {

// "'a', 'b', 'c' (and 4 more)": at most `max` names, each clipped.
std::string quoted(const std::vector<std::string>& names, std::size_t max = 6) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < max; ++i) s += (i ? ", '" : "'") + clipForMessage(names[i]) + "'";
  if (names.size() > max) s += " (and " + std::to_string(names.size() - max) + " more)";
  return s;
}

// "LOG:LINE" of row r (the header is line 1).
std::string rowPlace(const CsvLog& log, std::size_t r) {
  const long line = r < log.row_lines.size() ? log.row_lines[r] : static_cast<long>(r) + 2;
  return log.path + ":" + std::to_string(line);
}

void checkColumns(const CsvLog& log, const std::vector<std::string>& columns, const Config& c) {
  std::map<std::string, int> count;
  for (const std::string& n : log.names) {
    if (++count[n] == 2) throw ConfigError(log.path + ":1: column '" + clipForMessage(n) + "' appears twice");
  }
  std::vector<std::string> missing, foreign;
  for (const std::string& n : columns) {
    if (!count.count(n)) missing.push_back(n);
  }
  for (const std::string& n : log.names) {
    if (std::find(columns.begin(), columns.end(), n) == columns.end()) foreign.push_back(n);
  }
  if (missing.empty() && foreign.empty()) return;
  std::string what;
  if (!missing.empty()) what += "; missing: " + quoted(missing);
  if (!foreign.empty()) what += "; not written by a run of it: " + quoted(foreign);
  throw ConfigError(log.path + ":1: the columns are not those a run of " + c.source + " writes" + what +
                    " (the log is of another config, or of another vmsim)");
}

// Row r at t = r * log_every * control period, as the run computes it (k * dt).
void checkTimes(const CsvLog& log, const Config& c) {
  const double dt = c.sim.timestep * c.sim.control_every;
  const std::vector<double>& t = log.column(log_column::kTime);
  for (std::size_t r = 0; r < t.size(); ++r) {
    const double expected = static_cast<double>(r * static_cast<std::size_t>(c.log_every)) * dt;
    if (std::abs(t[r] - expected) <= 1e-9 * std::max(1.0, std::abs(expected))) continue;
    throw ConfigError(rowPlace(log, r) + ": column 't': " + formatNumber(t[r]) + " s, but a run of " + c.source +
                      " logs its row " + std::to_string(r + 1) + " at t = " + formatNumber(expected) +
                      " s (every output.log_every = " + std::to_string(c.log_every) +
                      " control periods of sim.timestep " + formatNumber(c.sim.timestep) + " s x sim.control_every " +
                      std::to_string(c.sim.control_every) + "; " + c.describeKey("sim.timestep") +
                      "); the log is not of this config");
  }
}

void checkRowCount(const CsvLog& log, const Config& c, const SummaryFile& s, const std::string& summary_path) {
  const std::size_t full = static_cast<std::size_t>(controlTicks(c.sim) / c.log_every) + 1;
  const std::size_t rows = log.rows();
  const std::string end =
      "sim.duration = " + formatNumber(c.sim.duration) + " s (" + c.describeKey("sim.duration") + ")";
  if (rows > full) {
    throw ConfigError(rowPlace(log, full) + ": the log goes on past the end of a run of " + c.source + " at " + end +
                      "; the log is not of this config");
  }
  const double last_t = log.column(log_column::kTime).back();
  if (s.present && s.control_ticks >= 1) {
    const std::size_t logged = static_cast<std::size_t>((s.control_ticks - 1) / c.log_every) + 1;
    if (rows != logged) {
      throw ConfigError(rowPlace(log, rows - 1) + ": the log has " + std::to_string(rows) + " rows, but " +
                        summary_path + " says the run had " + std::to_string(s.control_ticks) +
                        " control ticks (key 'control_ticks'), which log " + std::to_string(logged) +
                        " rows at output.log_every = " + std::to_string(c.log_every) +
                        "; the log and the summary are of different runs");
    }
  }
  if (rows < full && (!s.present || s.status == RunStatus::Ok)) {
    const std::string why = s.present ? "the run ended ok (" + summary_path + ": key 'status': 'ok')"
                                      : "there is no " + summary_path + " to say that the run ended early";
    throw ConfigError(rowPlace(log, rows - 1) + ": the log ends at t = " + formatNumber(last_t) + " s, but " + why +
                      " and a run of " + c.source + " ends at " + end +
                      "; the log and the config are of different runs");
  }
}

}  // namespace

std::uintmax_t maxLogBytes(const Config& config, const std::vector<std::string>& columns) {
  const RunSize size = estimateRunSize(config.sim, config.log_every, static_cast<int>(columns.size()));
  double header = 0;
  for (const std::string& n : columns) header += static_cast<double>(n.size() + 1);
  const double bytes = size.log_bytes + header;
  return bytes < 1.8e19 ? static_cast<std::uintmax_t>(bytes) : UINTMAX_MAX;
}

void checkLogFileSize(const std::string& log_path, const Config& config, const std::vector<std::string>& columns) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(log_path, ec);
  const std::uintmax_t most = maxLogBytes(config, columns);
  if (ec || size <= most) return;
  throw ConfigError(log_path + ": it is " + std::to_string(size) + " bytes, more than the " + std::to_string(most) +
                    " bytes a run of " + config.source + " writes (" + std::to_string(columns.size()) + " columns; " +
                    config.describeKey("sim.duration") + " = " + formatNumber(config.sim.duration) +
                    " s); the log is not of this config");
}

void checkLogMatchesConfig(const CsvLog& log, const std::vector<std::string>& columns, const Config& config,
                           const SummaryFile& summary, const std::string& summary_path) {
  if (log.rows() == 0) {
    throw ConfigError(log.path + ":2: no rows; a run logs at least its first control tick (t = 0)");
  }
  checkColumns(log, columns, config);
  checkTimes(log, config);
  checkRowCount(log, config, summary, summary_path);
}

}  // namespace vmsim
