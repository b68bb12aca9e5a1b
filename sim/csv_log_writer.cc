#include "sim/csv_log_writer.h"

#include <stdexcept>

namespace vmsim {

CsvLogWriter::CsvLogWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(std::make_unique<AtomicFile>(path)), columns_(columns.size()) {
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  file_->stream() << header << '\n';
  rows_ = std::make_unique<CsvRowWriter>(&file_->stream(), columns_);
}

void CsvLogWriter::writeRow(const double* values, size_t n) {
  if (n != columns_) throw std::logic_error("log row has " + std::to_string(n) + " values for " + std::to_string(columns_) + " columns");
  if (!file_) throw std::logic_error("log row written after close()");
  rows_->push(values);
}

void CsvLogWriter::close() {
  if (file_) {
    rows_->finish();
    file_->commit();
    file_.reset();
  }
}

}  // namespace vmsim
