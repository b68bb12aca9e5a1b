// log.csv: a header of column names, then one row per logged control tick, numbers in the
// shortest form that round-trips (std::to_chars), so equal runs give byte-identical logs.
// Streamed to a temporary file (formatted on a writer thread: sim/csv_row_writer.h) and
// renamed into place by close().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/atomic_file.h"
#include "sim/csv_row_writer.h"

namespace vmsim {

class CsvLogWriter {
 public:
  CsvLogWriter(const std::string& path, const std::vector<std::string>& columns);
  void writeRow(const double* values, size_t n);  // n == number of columns
  void close();                                   // commit; idempotent

 private:
  std::unique_ptr<AtomicFile> file_;
  size_t columns_;
  std::unique_ptr<CsvRowWriter> rows_;  // formats on its own thread
};

}  // namespace vmsim
