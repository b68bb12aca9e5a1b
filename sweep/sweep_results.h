// A sweep's outputs, all deterministic text (no wall times, numbers via formatNumber):
//   results.csv  one row per recorded run: index, label, status, the varied keys' values,
//                the metrics (sweepMetrics() order), reason; rows in index order
//   report.md    the table ranked by a metric, the best run marked, the failures listed
//   sweep.json   what merge needs: the sweep's fingerprint, size, shard, columns
// The same table is built by `sweep` (from run records) and by `merge` (from shards' CSVs),
// so merged shards give byte-identical files to the unsharded sweep.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sweep/sweep_runner.h"
#include "sweep/sweep_spec.h"

namespace vmsim {

// results.csv in memory: text cells, rows sorted by index.
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const;                      // -1 if absent
  std::size_t rowIndex(std::size_t row) const;                    // the row's run index
  double number(std::size_t row, const std::string& name) const;  // NaN if not a number
  const std::string& text(std::size_t row, const std::string& name) const;
};

// sweep.json: the description of a results directory.
struct SweepInfo {
  std::string name;
  std::string sweep_file;  // as given on the command line
  std::string base;        // `base:` as written in the sweep file
  std::string fingerprint;
  std::string rank_by;
  std::size_t total_runs = 0;
  std::string shard = "0/1";      // "I/N", or "merged"
  std::size_t runs_selected = 0;  // runs this directory was asked to run
  std::size_t runs_recorded = 0;  // rows in results.csv
  bool complete = false;          // every selected run recorded ok or diverged (incomplete_runs empty)
  // The selected runs without a whole result, in index order: failed (an output could not be
  // written, or the run threw), cancelled, or never recorded (not started, or a shard not merged).
  std::vector<std::size_t> incomplete_runs;
  std::vector<std::string> varied_keys;
  std::vector<std::string> common;  // "key=value" applied to every run
};

// The columns of results.csv for a sweep with these varied keys and run metrics (the sweep's
// metrics beyond sweepMetrics(), sweep_metrics.h), after the fixed ones.
std::vector<std::string> sweepColumns(const std::vector<std::string>& varied_keys,
                                      const std::vector<std::string>& run_metrics = {});

// One row per started record. `varied_values[i]` holds the varied keys' values of record i;
// `run_metrics` the sweep's run metric columns (a record without one: an empty cell).
SweepTable makeSweepTable(const SweepSpec& spec, const std::vector<SweepRunRecord>& records,
                          const std::vector<std::vector<std::string>>& varied_values,
                          const std::vector<std::string>& run_metrics = {});

// The table's run metric columns (those of sweepColumns' run_metrics), in column order.
std::vector<std::string> runMetricColumns(const SweepTable& table);

// CSV text (RFC 4180 quoting, '\n' line ends) and back. readSweepCsv throws std::runtime_error
// naming path:line on malformed input.
std::string sweepCsv(const SweepTable& table);
SweepTable parseSweepCsv(const std::string& text, const std::string& path);
SweepTable readSweepCsv(const std::string& path);

// Row positions ranked by info.rank_by: status ok first (by the metric, its direction, NaN
// last), then the others by index. Ties keep index order.
std::vector<std::size_t> rankRows(const SweepTable& table, const std::string& rank_by);

// The rows drawn in the overlay plot: all started rows in index order when there are at most
// `max_curves`, else the best `max_curves` in rank order.
std::vector<std::size_t> plotRows(const SweepTable& table, const std::string& rank_by, std::size_t max_curves);

// link_plot: end with links to error_norm.png, path.png and, for a table with task metrics,
// tasks.png (the caller draws them next to report.md). A table with run metrics gets a
// second table of them, in the same rank order.
std::string reportMarkdown(const SweepTable& table, const SweepInfo& info, bool link_plot = true);

std::string sweepInfoJson(const SweepInfo& info);
// The runs of `selected` (run indices, ascending) that `table` does not record as ok or
// diverged: SweepInfo::incomplete_runs.
std::vector<std::size_t> incompleteRuns(const SweepTable& table, const std::vector<std::size_t>& selected);
// The most bytes read back from a results.csv or progress.csv (about 2 million runs).
constexpr std::uintmax_t kMaxSweepTableBytes = 1ull << 30;

SweepInfo readSweepInfo(const std::string& path);  // throws std::runtime_error naming the file

// Merges shard tables of the same sweep: rows united and sorted by index. Identical
// duplicate rows are kept once; differing ones throw std::runtime_error naming `sources`.
SweepTable mergeSweepTables(const std::vector<SweepTable>& tables, const std::vector<std::string>& sources);

}  // namespace vmsim
