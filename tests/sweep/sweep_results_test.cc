#include "sweep/sweep_results.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sweep/sweep_metrics.h"

namespace vmsim {
namespace {

// A table with the real columns for varied key "controller.gain"; metrics all `m` except rms.
SweepTable table(const std::vector<std::tuple<int, std::string, std::string, double>>& rows) {
  SweepTable t;
  t.columns = sweepColumns({"controller.gain"});
  for (const auto& [index, label, status, rms] : rows) {
    std::vector<std::string> r = {std::to_string(index), label, status, "1"};
    for (const SweepMetric& m : sweepMetrics())
      r.push_back(std::string(m.name) == "rms_position_error_m" ? std::to_string(rms) : "0.5");
    r.push_back(status == "ok" ? "" : "why, \"quoted\"\nsecond line");
    t.rows.push_back(r);
  }
  return t;
}

TEST(SweepResults, ColumnsAreLeadVariedMetricsReason) {
  const std::vector<std::string> c = sweepColumns({"controller.gain", "controller.feedforward"});
  ASSERT_EQ(c.size(), 3 + 2 + sweepMetrics().size() + 1);
  EXPECT_EQ(c[0], "index");
  EXPECT_EQ(c[3], "controller.gain");
  EXPECT_EQ(c[5], "rms_position_error_m");
  EXPECT_EQ(c.back(), "reason");
}

TEST(SweepResults, CsvRoundTripsQuotedFields) {
  const SweepTable t = table({{0, "gain=1, ff=true", "ok", 0.1}, {1, "say \"hi\"", "diverged", 0.2}});
  const std::string csv = sweepCsv(t);
  EXPECT_NE(csv.find("\"gain=1, ff=true\""), std::string::npos);
  EXPECT_NE(csv.find("\"say \"\"hi\"\"\""), std::string::npos);
  const SweepTable back = parseSweepCsv(csv, "r.csv");
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_EQ(sweepCsv(back), csv);
  EXPECT_EQ(back.text(1, "reason"), "why, \"quoted\"\nsecond line");
  EXPECT_EQ(back.rowIndex(1), 1u);
  EXPECT_DOUBLE_EQ(back.number(0, "rms_position_error_m"), 0.1);
}

TEST(SweepResults, MalformedCsvNamesFileAndLine) {
  const std::string header = sweepCsv(table({}));
  try {
    parseSweepCsv(header + "0,a,ok\n", "r.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("r.csv:2: 3 fields"), std::string::npos) << e.what();
  }
  const std::string full = sweepCsv(table({{0, "a", "ok", 0.1}}));
  EXPECT_THROW(parseSweepCsv(full.substr(0, full.size() - 3), "r.csv"), std::runtime_error);  // truncated
  EXPECT_THROW(parseSweepCsv("", "r.csv"), std::runtime_error);
  EXPECT_THROW(parseSweepCsv("a,b\n", "r.csv"), std::runtime_error);  // not our header
}

TEST(SweepResults, RankingPutsOkRunsFirstByTheMetricThenTheRest) {
  SweepTable t = table(
      {{0, "a", "ok", 0.3}, {1, "b", "diverged", 0.0}, {2, "c", "ok", 0.1}, {3, "d", "ok", NAN}, {4, "e", "ok", 0.1}});
  t.rows[3][static_cast<size_t>(t.column("rms_position_error_m"))] = "nan";
  EXPECT_EQ(rankRows(t, "rms_position_error_m"), (std::vector<size_t>{2, 4, 0, 3, 1}));
  // Higher is better for min_sigma_min.
  t.rows[0][static_cast<size_t>(t.column("min_sigma_min"))] = "0.9";
  EXPECT_EQ(rankRows(t, "min_sigma_min").front(), 0u);
  EXPECT_THROW(rankRows(t, "nosuch"), std::invalid_argument);
}

TEST(SweepResults, PlotRowsAreAllRunsOrTheBestOnes) {
  const SweepTable t = table({{0, "a", "ok", 0.3}, {1, "b", "ok", 0.1}, {2, "c", "ok", 0.2}});
  EXPECT_EQ(plotRows(t, "rms_position_error_m", 3), (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(plotRows(t, "rms_position_error_m", 2), (std::vector<size_t>{1, 2}));
}

TEST(SweepResults, ReportMarksTheBestAndListsFailures) {
  SweepInfo info;
  info.name = "demo";
  info.base = "../x.yaml";
  info.rank_by = "rms_position_error_m";
  info.total_runs = 3;
  info.complete = true;
  const SweepTable t = table({{0, "slow", "ok", 0.3}, {1, "fast", "ok", 0.1}, {2, "wild", "diverged", 0.0}});
  const std::string md = reportMarkdown(t, info);
  EXPECT_NE(md.find("# Sweep `demo`"), std::string::npos);
  EXPECT_NE(md.find("| **1 (best)** | 1 | **fast** | ok | **0.1** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | 0 | slow | ok | 0.3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| - | 2 | wild | diverged |"), std::string::npos) << md;
  EXPECT_NE(md.find("- run 2 (wild): diverged: why, \"quoted\""), std::string::npos) << md;
  EXPECT_NE(md.find("3 of 3 runs recorded: 1 diverged, 2 ok."), std::string::npos) << md;
  EXPECT_EQ(md.find("Incomplete"), std::string::npos);
}

TEST(SweepResults, InfoJsonRoundTrips) {
  SweepInfo i;
  i.name = "n";
  i.sweep_file = "s.yaml";
  i.base = "b.yaml";
  i.fingerprint = "0123456789abcdef";
  i.rank_by = "peak_speed";
  i.total_runs = 7;
  i.shard = "2/3";
  i.runs_selected = 2;
  i.runs_recorded = 1;
  i.varied_keys = {"controller.gain"};
  i.common = {"sim.duration=1"};
  const std::string json = sweepInfoJson(i);
  const std::string path = ::testing::TempDir() + "/sweep_info_test.json";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(json.c_str(), f);
  std::fclose(f);
  EXPECT_EQ(sweepInfoJson(readSweepInfo(path)), json);
  EXPECT_THROW(readSweepInfo(path + ".missing"), std::runtime_error);
}

TEST(SweepResults, MergeSortsByIndexAndRejectsConflictingDuplicates) {
  const SweepTable a = table({{0, "a", "ok", 0.3}, {2, "c", "ok", 0.2}});
  const SweepTable b = table({{1, "b", "ok", 0.1}});
  const SweepTable m = mergeSweepTables({a, b, b}, {"A", "B", "B2"});  // identical duplicates are fine
  ASSERT_EQ(m.rows.size(), 3u);
  for (size_t r = 0; r < 3; ++r) EXPECT_EQ(m.rowIndex(r), r);
  const SweepTable b_other = table({{1, "b", "ok", 0.4}});
  EXPECT_THROW(mergeSweepTables({a, b, b_other}, {"A", "B", "C"}), std::runtime_error);
  SweepTable other_columns = b;
  other_columns.columns[3] = "controller.damping";
  EXPECT_THROW(mergeSweepTables({a, other_columns}, {"A", "X"}), std::runtime_error);
}

}  // namespace
}  // namespace vmsim
