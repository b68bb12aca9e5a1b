// Reader for the run log (log.csv): a header of column names, then rows of numbers.
#pragma once

#include <string>
#include <vector>

namespace vmsim::render {

// Column-major table; columns are selected by name, never by position.
struct CsvLog {
  std::string path;
  std::vector<std::string> names;            // header, in file order
  std::vector<std::vector<double>> columns;  // columns[i] holds every row of names[i]

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  bool has(const std::string& name) const;
  // Throws std::runtime_error naming the file and listing the columns if absent.
  const std::vector<double>& column(const std::string& name) const;
  // Names starting with `prefix` (e.g. "zeta_"), in file order.
  std::vector<std::string> namesWithPrefix(const std::string& prefix) const;
};

// Throws std::runtime_error naming `path` (and line) if missing, empty or malformed.
CsvLog readCsvLog(const std::string& path);

}  // namespace vmsim::render
