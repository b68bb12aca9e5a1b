// `vmsim bench --all` (app/bench_page.h): the table it prints has every figure, in order, each
// with a measured value, and docs/performance.md's current table has a row for every one.
// The values are measured, never asserted (short runs check the table, not the machine).
#include "app/bench_page.h"

#include <sstream>

#include <gtest/gtest.h>

#include "tests/app/cli_test_support.h"
#include "tests/repo_path.h"

namespace vmsim::app {
namespace {

// The rows "| figure | command | value |" of a Markdown table in `text`, header and rule left out.
std::vector<std::vector<std::string>> tableRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0 || line.rfind("|---", 0) == 0 || line.rfind("| figure |", 0) == 0) continue;
    std::vector<std::string> cells;
    for (size_t at = 2; at < line.size();) {
      const size_t bar = line.find(" |", at);
      if (bar == std::string::npos) break;
      cells.push_back(line.substr(at, bar - at));
      at = bar + 3;
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(BenchPage, TheTableHasEveryFigureInOrderWithAMeasuredValue) {
  const testing::CommandResult r = testing::runVmsim("bench --all --repeat 1 --seconds 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = tableRows(r.output);
  const std::vector<std::string> figures = benchPageFigures();
  ASSERT_EQ(rows.size(), figures.size()) << r.output;
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 3u) << r.output;
    EXPECT_EQ(rows[i][0], figures[i]);
    EXPECT_NE(rows[i][2].find_first_of("0123456789"), std::string::npos) << rows[i][0] << ": " << rows[i][2];
  }
}

TEST(BenchPage, ThePerformanceDocHasARowForEveryFigure) {
  const auto rows = tableRows(testing::readFileText(testing::repoPath("docs/performance.md")));
  for (const std::string& figure : benchPageFigures()) {
    bool found = false;
    for (const auto& row : rows) found = found || (!row.empty() && row[0] == figure);
    EXPECT_TRUE(found) << "docs/performance.md has no row '" << figure << "' (vmsim bench --all prints it)";
  }
}

}  // namespace
}  // namespace vmsim::app
