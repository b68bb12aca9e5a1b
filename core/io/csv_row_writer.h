// Rows of doubles as CSV text on a writer thread (for log.csv): the numbers in the shortest
// form that round-trips (core/io/number_format.h), comma-separated, one row per line, in the
// order pushed, so the text is the same as formatting them in the caller's thread.
// Why a thread: std::to_chars costs ~0.5k instructions a number, a third of a 6-DOF arm's
// control tick with the log on. push() only copies the n doubles into a ring of kRingRows
// preallocated rows (no allocation, no lock; it waits only while the ring is full); the
// writer formats and writes them to the stream. finish() drains and stops the writer; the
// stream is not touched by it afterwards (the owner commits or discards the file).
// A row may carry `payload` more doubles after its columns, from which a RowDeriver fills
// some of the columns on the writer thread before they are formatted (log.csv's
// singular-value measures from the Jacobian the tick copied: the control thread does not
// wait for them). The payload is not written. A row pushed with write = false is only derived
// (a tick that is not logged still counts in the run's measures); with no stream (out null)
// every row must be such a row.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/pooled_thread.h"

namespace vmsim {

// Fills columns of a row from its payload, on the writer thread, one row at a time.
class RowDeriver {
 public:
  virtual ~RowDeriver() = default;
  // row: the pushed columns (some to fill) followed by the payload; written: whether the row
  // goes to the stream (false: a row pushed only to be derived).
  virtual void derive(double* row, bool written) = 0;
};

class CsvRowWriter {
 public:
  // out: the stream rows are written to, or null (derive only).
  CsvRowWriter(std::ostream* out, size_t columns, size_t payload = 0, RowDeriver* deriver = nullptr);
  ~CsvRowWriter();  // finish()
  CsvRowWriter(const CsvRowWriter&) = delete;
  CsvRowWriter& operator=(const CsvRowWriter&) = delete;

  void push(const double* values, bool write = true);  // `columns` values, then `payload` more
  void finish();                                       // every pushed row written; idempotent
  size_t columns() const { return columns_; }

  static constexpr size_t kRingRows = 4096;

 private:
  void writerLoop();
  void waitForRows();  // the writer, idle: one polling interval, or until finish()

  std::ostream* out_;
  size_t columns_;
  size_t width_;                    // columns_ + payload
  RowDeriver* deriver_;             // may be null; used by the writer thread only
  std::unique_ptr<double[]> ring_;  // kRingRows x width_, each row written by push() before it is read
  std::vector<char> write_;         // kRingRows: whether the row in that slot is written
  // Each thread's counter on a cache line of its own: the other thread's stores to it do not
  // invalidate the line the fields above (read by both on every row) are on.
  alignas(64) std::atomic<size_t> produced_{0};  // rows pushed (the control thread's)
  alignas(64) std::atomic<size_t> consumed_{0};  // rows written (the writer's)
  alignas(64) std::atomic<bool> stop_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::string text_;     // the writer's buffer
  PooledThread writer_;  // a pooled thread: a short run does not start one (core/io/pooled_thread.h)
};

}  // namespace vmsim
