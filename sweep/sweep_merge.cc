#include "sweep/sweep_merge.h"

#include <filesystem>

#include "core/config/config_schema.h"
#include "core/io/text_file.h"

namespace vmsim {
namespace fs = std::filesystem;

SweepMerge mergeSweepDirs(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw ConfigError("merge: no directories given");
  std::vector<SweepTable> tables;
  std::vector<SweepInfo> infos;
  for (const std::string& d : dirs) {
    for (const char* f : {"sweep.json", "results.csv"}) {
      const std::string path = (fs::path(d) / f).string();
      const std::string why = inputFileProblem(path, kMaxSweepTableBytes);
      if (why == "does not exist") {
        throw ConfigError(d + ": no " + f + " (is this the --out directory of a `vmsim sweep --shard I/N` run?)");
      }
      if (!why.empty()) throw ConfigError(path + ": cannot read it: it " + why);
    }
    infos.push_back(readSweepInfo((fs::path(d) / "sweep.json").string()));
    tables.push_back(readSweepCsv((fs::path(d) / "results.csv").string()));
    const SweepInfo& first = infos.front();
    const SweepInfo& i = infos.back();
    if (i.fingerprint != first.fingerprint || i.total_runs != first.total_runs) {
      throw ConfigError(d + ": it holds sweep '" + i.name + "' (fingerprint " + i.fingerprint + ", " +
                        std::to_string(i.total_runs) + " runs) but " + dirs.front() + " holds '" + first.name +
                        "' (fingerprint " + first.fingerprint + ", " + std::to_string(first.total_runs) +
                        " runs): shards of different sweeps (or of different --set) cannot be merged");
    }
  }
  SweepMerge m;
  m.table = mergeSweepTables(tables, dirs);
  m.info = infos.front();
  m.info.shard = "0/1";
  m.info.runs_selected = m.info.total_runs;
  m.info.runs_recorded = m.table.rows.size();
  std::size_t next = 0;
  for (std::size_t r = 0; r < m.table.rows.size(); ++r) {
    const std::size_t index = m.table.rowIndex(r);
    if (index >= m.info.total_runs) {
      throw std::runtime_error("run index " + std::to_string(index) + " is beyond the sweep's " +
                               std::to_string(m.info.total_runs) + " runs");
    }
    for (; next < index; ++next) m.missing.push_back(next);
    next = index + 1;
    if (m.table.text(r, "status") == "cancelled") ++m.cancelled;
    if (m.table.text(r, "status") == "failed") ++m.failed;
  }
  for (; next < m.info.total_runs; ++next) m.missing.push_back(next);
  std::vector<std::size_t> all(m.info.total_runs);
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  m.info.incomplete_runs = incompleteRuns(m.table, all);
  m.info.complete = m.info.incomplete_runs.empty();
  return m;
}

}  // namespace vmsim
