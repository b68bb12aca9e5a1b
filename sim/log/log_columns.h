// A block of log.csv columns: the names (fixed at the start of a run), each with its unit and
// meaning (summary.json's "columns", the README's log.csv table), and the function that writes
// one value per name for a logged tick. The run log (sim/log/run_log.h) concatenates the blocks; a
// vehicle supplies its own (Vehicle::logColumns). To add columns, see docs/architecture.md
// ("A log column").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/tick_record.h"

namespace vmsim {

struct LogColumns {
  std::vector<std::string> names;
  // Per name, same index: the unit ("" where unitless) and what the value is. A block that
  // sets only names has them empty (summary.json then says "").
  std::vector<std::string> units, meanings;
  // Writes names.size() values to out[0 .. names.size()-1]; must not allocate.
  std::function<void(const TickRecord& tick, double* out)> fill;
  // Optional, for values too costly for the control thread: capture() copies `payload`
  // doubles of the tick (control thread, no allocation), and derive() computes the values of
  // the columns fill() left from them, on log.csv's writer thread (one row at a time, in
  // order; it may keep buffers). Both or neither. `written`: whether the row goes to log.csv;
  // a row that does not counts only in the run's smallest sigma_min, `min_sigma_min` so far,
  // and derive may write that value where it shows the row's sigma_min is not below it.
  std::size_t payload = 0;
  std::function<void(const TickRecord& tick, double* payload)> capture;
  std::function<void(const double* payload, bool written, double min_sigma_min, double* out)> derive;

  void add(std::string name, std::string unit, std::string meaning) {
    units.resize(names.size());
    meanings.resize(names.size());
    names.push_back(std::move(name));
    units.push_back(std::move(unit));
    meanings.push_back(std::move(meaning));
  }
  const std::string& unit(std::size_t i) const { return i < units.size() ? units[i] : kNone; }
  const std::string& meaning(std::size_t i) const { return i < meanings.size() ? meanings[i] : kNone; }

 private:
  static inline const std::string kNone;
};

// One column's name, unit ("" where unitless) and meaning (summary.json's "columns").
struct LogColumnInfo {
  std::string name, unit, meaning;
};

}  // namespace vmsim
