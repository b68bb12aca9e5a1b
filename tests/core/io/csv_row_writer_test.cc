// The writer thread's text equals formatting the same rows in the caller's thread.
#include "core/io/csv_row_writer.h"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "core/io/number_format.h"

namespace vmsim {
namespace {

TEST(CsvRowWriter, SameTextAsSynchronousFormattingOverManyRingLaps) {
  const size_t columns = 7;
  const size_t rows = 3 * CsvRowWriter::kRingRows + 123;  // the ring wraps around
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  std::ostringstream async_out;
  std::string expected;
  {
    CsvRowWriter w(&async_out, columns);
    std::vector<double> row(columns);
    for (size_t r = 0; r < rows; ++r) {
      for (size_t i = 0; i < columns; ++i) row[i] = g(rng) * std::pow(10.0, static_cast<double>(i) - 3);
      if (r == 17) row[2] = std::numeric_limits<double>::quiet_NaN();
      if (r == 18) row[3] = -std::numeric_limits<double>::infinity();
      w.push(row.data());
      for (size_t i = 0; i < columns; ++i) {
        if (i) expected += ',';
        appendNumber(&expected, row[i]);
      }
      expected += '\n';
    }
    w.finish();
    EXPECT_EQ(async_out.str(), expected);
    w.finish();  // idempotent
  }
  EXPECT_EQ(async_out.str(), expected);  // the destructor wrote nothing more
}

TEST(CsvRowWriter, DestroyedWithoutFinishWritesEverything) {
  std::ostringstream out;
  {
    CsvRowWriter w(&out, 2);
    const double row[2] = {0.5, 1e-300};
    w.push(row);
  }
  EXPECT_EQ(out.str(), "0.5,1e-300\n");
}

// A row's payload: the deriver fills column 1 from it on the writer thread (not the
// pushing one), over ring laps; the payload itself is not written.
TEST(CsvRowWriter, APayloadDerivesColumnsOnTheWriterThreadAndIsNotWritten) {
  struct Doubler : RowDeriver {
    std::thread::id thread;
    long rows = 0;
    void derive(double* row, bool written) override {  // columns [a, _], payload [b, c]: column 1 = b * c
      EXPECT_TRUE(written);
      row[1] = row[2] * row[3];
      thread = std::this_thread::get_id();
      ++rows;
    }
  } doubler;
  std::ostringstream out;
  std::string expected;
  const size_t rows = CsvRowWriter::kRingRows + 77;
  {
    CsvRowWriter w(&out, 2, 2, &doubler);
    for (size_t r = 0; r < rows; ++r) {
      const double a = static_cast<double>(r), b = 0.5 + static_cast<double>(r % 9), c = -1.25;
      const double row[4] = {a, std::numeric_limits<double>::quiet_NaN(), b, c};  // column 1 left to derive
      w.push(row);
      appendNumber(&expected, a);
      expected += ',';
      appendNumber(&expected, b * c);
      expected += '\n';
    }
    w.finish();
  }
  EXPECT_EQ(out.str(), expected);
  EXPECT_EQ(doubler.rows, static_cast<long>(rows));
  EXPECT_NE(doubler.thread, std::this_thread::get_id());
}

}  // namespace
}  // namespace vmsim
