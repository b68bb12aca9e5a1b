#include "core/io/csv_row_writer.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/io/number_format.h"

namespace vmsim {

namespace {
constexpr size_t kRowsPerWrite = 64;
// How long an idle writer sleeps before it looks for rows again (finish() wakes it at once).
constexpr auto kIdleWait = std::chrono::microseconds(200);
}  // namespace

CsvRowWriter::CsvRowWriter(std::ostream* out, size_t columns, size_t payload, RowDeriver* deriver)
    : out_(out),
      columns_(columns),
      width_(columns + payload),
      deriver_(deriver),
      ring_(new double[kRingRows * width_]),  // not zeroed: a short run touches only its rows' pages
      write_(kRingRows, 0) {
  text_.reserve(kRowsPerWrite * 32 * std::max<size_t>(columns_, 1));
  writer_ = PooledThread([this] { writerLoop(); });
}

CsvRowWriter::~CsvRowWriter() { finish(); }

void CsvRowWriter::push(const double* values, bool write) {
  const size_t row = produced_.load(std::memory_order_relaxed);
  while (row - consumed_.load(std::memory_order_acquire) >= kRingRows) {
    std::this_thread::sleep_for(std::chrono::microseconds(50));  // ring full: the writer is behind
  }
  std::copy(values, values + width_, ring_.get() + (row % kRingRows) * width_);
  write_[row % kRingRows] = write && out_ != nullptr;
  produced_.store(row + 1, std::memory_order_release);
}

void CsvRowWriter::waitForRows() {
  std::unique_lock<std::mutex> lock(wake_mutex_);
  wake_.wait_for(lock, kIdleWait, [&] { return stop_.load(std::memory_order_relaxed); });
}

void CsvRowWriter::writerLoop() {
  size_t row = 0;
  for (;;) {
    // stop_ before produced_: rows pushed before finish() set stop_ are all seen.
    const bool stopping = stop_.load(std::memory_order_acquire);
    const size_t available = produced_.load(std::memory_order_acquire);
    if (row == available) {
      if (stopping) return;
      waitForRows();
      continue;
    }
    const size_t end = std::min(available, row + kRowsPerWrite);
    text_.clear();
    for (; row < end; ++row) {
      double* v = ring_.get() + (row % kRingRows) * width_;
      const bool written = write_[row % kRingRows] != 0;
      if (deriver_) deriver_->derive(v, written);  // the slot is the writer's until consumed_ passes it
      if (!written) continue;
      for (size_t i = 0; i < columns_; ++i) {
        if (i) text_ += ',';
        appendNumber(&text_, v[i]);
      }
      text_ += '\n';
    }
    if (!text_.empty()) *out_ << text_;
    consumed_.store(row, std::memory_order_release);
  }
}

void CsvRowWriter::finish() {
  if (writer_.joinable()) {
    {
      const std::lock_guard<std::mutex> lock(wake_mutex_);
      stop_.store(true, std::memory_order_release);
    }
    wake_.notify_one();
    writer_.join();
  }
}

}  // namespace vmsim
