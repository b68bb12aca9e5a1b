// The writer thread's text equals formatting the same rows in the caller's thread.
#include "core/csv_row_writer.h"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/number_format.h"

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

}  // namespace
}  // namespace vmsim
