#include "sweep/sweep_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/version.h"
#include "sim/model/mujoco_model.h"
#include "sweep/sweep_metrics.h"

namespace vmsim {
namespace {

const std::vector<std::string> kLeadColumns = {"index", "label", "status"};

bool needsQuotes(const std::string& s) {
  if (s.empty()) return false;
  if (s.front() == ' ' || s.back() == ' ') return true;
  return s.find_first_of(",\"\n\r") != std::string::npos;
}

void appendCell(std::string* out, const std::string& s) {
  if (!needsQuotes(s)) {
    *out += s;
    return;
  }
  *out += '"';
  for (char c : s) {
    if (c == '"') *out += '"';
    *out += c;
  }
  *out += '"';
}

// Report numbers: 4 significant digits, deterministic.
std::string shortNumber(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end == cell.c_str()) return cell;
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

// Markdown table cell: '|' escaped, newlines flattened.
std::string mdCell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// The markdown table of `columns` for the rows in `order` (rankRows): rank, run, label,
// status, then the columns; the best ok run in bold, its rank_by value too.
void rankedTable(std::ostringstream* out, const SweepTable& table, const std::vector<size_t>& order,
                 const std::vector<std::string>& columns, const std::string& rank_by) {
  std::ostringstream& s = *out;
  s << "| rank | run | label | status |";
  for (const std::string& n : columns) s << " " << n << " |";
  s << "\n|---:|---:|---|---|";
  for (size_t i = 0; i < columns.size(); ++i) s << "---:|";
  s << "\n";
  size_t rank = 0;
  for (size_t r : order) {
    const bool ok = table.text(r, "status") == "ok";
    const bool best = ok && rank == 0;
    if (ok) ++rank;
    const std::string b = best ? "**" : "";
    s << "| " << (ok ? b + std::to_string(rank) + (best ? " (best)" : "") + b : std::string("-")) << " | "
      << table.text(r, "index") << " | " << b << mdCell(table.text(r, "label")) << b << " | " << table.text(r, "status")
      << " |";
    for (const std::string& n : columns) {
      std::string v = shortNumber(table.text(r, n));
      if ((v.empty() || v == "nan") && n == "settle_time_s")
        v = "not settled";  // as vmsim run prints it
      else if (v.empty() || v == "nan")
        v = "-";
      s << " " << (best && n == rank_by ? "**" + v + "**" : v) << " |";
    }
    s << "\n";
  }
}

}  // namespace

int SweepTable::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::string& SweepTable::text(std::size_t row, const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw std::runtime_error("results table has no column '" + name + "'");
  return rows.at(row).at(static_cast<size_t>(c));
}

double SweepTable::number(std::size_t row, const std::string& name) const {
  const std::string& s = text(row, name);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::numeric_limits<double>::quiet_NaN();
  return v;
}

std::size_t SweepTable::rowIndex(std::size_t row) const {
  return static_cast<std::size_t>(std::stoull(text(row, "index")));
}

std::vector<std::string> sweepColumns(const std::vector<std::string>& varied_keys,
                                      const std::vector<std::string>& run_metrics) {
  std::vector<std::string> c = kLeadColumns;
  c.insert(c.end(), varied_keys.begin(), varied_keys.end());
  for (const SweepMetric& m : sweepMetrics()) c.push_back(m.name);
  c.insert(c.end(), run_metrics.begin(), run_metrics.end());
  c.push_back("reason");
  return c;
}

std::vector<std::string> runMetricColumns(const SweepTable& table) {
  // After the last fixed metric, before reason.
  const int last_fixed = table.column(sweepMetrics().back().name);
  std::vector<std::string> out;
  if (last_fixed < 0) return out;
  for (size_t c = static_cast<size_t>(last_fixed) + 1; c < table.columns.size(); ++c) {
    if (table.columns[c] != "reason") out.push_back(table.columns[c]);
  }
  return out;
}

SweepTable makeSweepTable(const SweepSpec& spec, const std::vector<SweepRunRecord>& records,
                          const std::vector<std::vector<std::string>>& varied_values,
                          const std::vector<std::string>& run_metrics) {
  SweepTable t;
  t.columns = sweepColumns(spec.varied_keys, run_metrics);
  std::vector<size_t> order(records.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return records[a].index < records[b].index; });
  for (size_t i : order) {
    const SweepRunRecord& r = records[i];
    if (!r.started()) continue;
    std::vector<std::string> row;
    row.push_back(std::to_string(r.index));
    row.push_back(spec.runs.at(r.index).label);
    row.push_back(r.status);
    for (const std::string& v : varied_values.at(i)) row.push_back(v);
    for (size_t m = 0; m < sweepMetrics().size(); ++m) {
      // No value (never settled; a run that failed before it had metrics): an empty field.
      const double v = m < r.metrics.size() ? r.metrics[m] : std::numeric_limits<double>::quiet_NaN();
      row.push_back(std::isnan(v) ? std::string() : formatNumber(v));
    }
    for (const std::string& name : run_metrics) {
      const auto it = r.run_metrics.find(name);
      row.push_back(it == r.run_metrics.end() || std::isnan(it->second) ? std::string() : formatNumber(it->second));
    }
    row.push_back(r.reason);
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string sweepCsv(const SweepTable& table) {
  std::string out;
  for (size_t i = 0; i < table.columns.size(); ++i) {
    if (i) out += ',';
    appendCell(&out, table.columns[i]);
  }
  out += '\n';
  for (const auto& row : table.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      appendCell(&out, row[i]);
    }
    out += '\n';
  }
  return out;
}

SweepTable parseSweepCsv(const std::string& text, const std::string& path) {
  std::vector<std::vector<std::string>> records;
  std::vector<size_t> lines;  // line where each record starts
  std::vector<std::string> rec;
  std::string cell;
  bool quoted = false, cell_started = false;
  size_t line = 1;
  lines.push_back(1);
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"' && !cell_started) {
      quoted = true;
      cell_started = true;
    } else if (c == ',') {
      rec.push_back(cell);
      cell.clear();
      cell_started = false;
    } else if (c == '\n') {
      rec.push_back(cell);
      cell.clear();
      cell_started = false;
      records.push_back(rec);
      rec.clear();
      ++line;
      lines.push_back(line);
    } else if (c != '\r') {
      cell += c;
      cell_started = true;
    }
  }
  if (quoted) throw std::runtime_error(path + ":" + std::to_string(line) + ": unterminated quoted field");
  if (cell_started || !rec.empty()) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": the last line has no line end (truncated file?)");
  }
  if (records.empty()) throw std::runtime_error(path + ": empty results file (no header)");
  SweepTable t;
  t.columns = records[0];
  for (const std::string& c : kLeadColumns) {
    if (t.column(c) < 0)
      throw std::runtime_error(path + ":1: the header has no '" + c + "' column; not a vmsim results.csv");
  }
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.columns.size()) {
      throw std::runtime_error(path + ":" + std::to_string(lines[r]) + ": " + std::to_string(records[r].size()) +
                               " fields, the header has " + std::to_string(t.columns.size()));
    }
    const std::string& idx = records[r][0];
    if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) {
      throw std::runtime_error(path + ":" + std::to_string(lines[r]) + ": index '" + idx + "' is not a whole number");
    }
    t.rows.push_back(records[r]);
  }
  return t;
}

SweepTable readSweepCsv(const std::string& path) {
  std::string text;
  if (!readTextFile(path, &text, kMaxSweepTableBytes)) {
    const std::string why = inputFileProblem(path, kMaxSweepTableBytes);
    throw std::runtime_error(path + ": cannot read: " + (why.empty() ? "cannot be opened" : why));
  }
  return parseSweepCsv(text, path);
}

std::vector<std::size_t> rankRows(const SweepTable& table, const std::string& rank_by) {
  if (findSweepMetric(rank_by) < 0 && (!isRunMetricName(rank_by) || table.column(rank_by) < 0)) {
    std::string names = sweepMetricNames();
    for (const std::string& n : runMetricColumns(table)) names += ", " + n;
    throw std::invalid_argument("rank_by '" + rank_by + "' is not a metric; metrics are: " + names);
  }
  const bool lower = sweepMetricLowerIsBetter(rank_by);
  std::vector<size_t> order(table.rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](size_t r) {
    const bool ok = table.text(r, "status") == "ok";
    const double v = table.number(r, rank_by);
    return std::make_tuple(ok ? 0 : 1, ok && std::isnan(v) ? 1 : 0, ok && !std::isnan(v) ? (lower ? v : -v) : 0.0,
                           table.rowIndex(r));
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  return order;
}

std::vector<std::size_t> plotRows(const SweepTable& table, const std::string& rank_by, std::size_t max_curves) {
  if (table.rows.size() <= max_curves) {
    std::vector<size_t> all(table.rows.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
  }
  std::vector<size_t> ranked = rankRows(table, rank_by);
  ranked.resize(max_curves);
  return ranked;
}

std::string reportMarkdown(const SweepTable& table, const SweepInfo& info, bool link_plot) {
  const bool lower = sweepMetricLowerIsBetter(info.rank_by);
  std::map<std::string, size_t> by_status;
  for (size_t r = 0; r < table.rows.size(); ++r) ++by_status[table.text(r, "status")];

  std::ostringstream s;
  s << "# Sweep `" << info.name << "`\n\n";
  s << "Base config `" << info.base << "`";
  if (!info.common.empty()) {
    s << "; for every run:";
    for (const std::string& c : info.common) s << " `" << c << "`";
  }
  s << ".\n\n";
  s << table.rows.size() << " of " << info.total_runs << " runs recorded";
  if (info.shard != "0/1") s << " (shard " << info.shard << ")";
  s << ":";
  bool first = true;
  for (const auto& [status, n] : by_status) {
    s << (first ? " " : ", ") << n << " " << status;
    first = false;
  }
  s << ".";
  if (!info.complete) s << " **Incomplete:** runs are missing, failed or were cancelled.";
  s << "\n\nRanked by `" << info.rank_by << "` (" << (lower ? "lower" : "higher")
    << " is better); the best run is in bold.\n\n";

  std::vector<std::string> metrics;
  for (const SweepMetric& sm : sweepMetrics()) {
    const std::string n = sm.name;
    if (n != "control_ticks") metrics.push_back(n);
  }
  const std::vector<size_t> order = rankRows(table, info.rank_by);
  rankedTable(&s, table, order, metrics, info.rank_by);
  const std::vector<std::string> more = runMetricColumns(table);
  if (!more.empty()) {
    s << "\n## Task, joint, vehicle and effort metrics\n\nThe same runs in the same order (columns: see "
         "docs/sweep.md; `-`: the run has no such value).\n\n";
    rankedTable(&s, table, order, more, info.rank_by);
  }
  bool any_bad = false;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (table.text(r, "status") == "ok") continue;
    if (!any_bad) s << "\n## Runs that did not finish ok\n\n";
    any_bad = true;
    s << "- run " << table.text(r, "index") << " (" << table.text(r, "label") << "): " << table.text(r, "status")
      << ": " << table.text(r, "reason") << "\n";
  }
  s << "\nColumns: see docs/sweep.md. Every run's parameters and metrics: `results.csv`; fingerprint `"
    << info.fingerprint << "`.\n";
  if (link_plot) {
    s << "\n![Position error norm of the runs against time](error_norm.png)\n";
    s << "\n![End-effector paths of the runs in the task plane](path.png)\n";
    bool tasks = false;
    for (const std::string& c : runMetricColumns(table)) tasks = tasks || c.rfind("task_", 0) == 0;
    if (tasks) s << "\n![Error norm of each task of the stack, all runs](tasks.png)\n";
  }
  return s.str();
}

std::string sweepInfoJson(const SweepInfo& i) {
  nlohmann::ordered_json j;
  j["format"] = "vmsim-sweep-1";
  j["vmsim_version"] = buildVersion();
  j["mujoco_version"] = mujocoVersion();
  j["name"] = i.name;
  j["sweep_file"] = i.sweep_file;
  j["base"] = i.base;
  j["fingerprint"] = i.fingerprint;
  j["rank_by"] = i.rank_by;
  j["total_runs"] = i.total_runs;
  j["shard"] = i.shard;
  j["runs_selected"] = i.runs_selected;
  j["runs_recorded"] = i.runs_recorded;
  j["complete"] = i.complete;
  j["incomplete_runs"] = i.incomplete_runs;
  j["varied_keys"] = i.varied_keys;
  j["common"] = i.common;
  return j.dump(2) + "\n";
}

SweepInfo readSweepInfo(const std::string& path) {
  std::string text;
  if (!readTextFile(path, &text)) {
    const std::string why = inputFileProblem(path);
    throw std::runtime_error(path + ": cannot read: " + (why.empty() ? "cannot be opened" : why) +
                             " (is this a `vmsim sweep` output directory?)");
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("format", "") != "vmsim-sweep-1") throw std::runtime_error("not a vmsim sweep description (format)");
    SweepInfo i;
    i.name = j.at("name").get<std::string>();
    i.sweep_file = j.at("sweep_file").get<std::string>();
    i.base = j.at("base").get<std::string>();
    i.fingerprint = j.at("fingerprint").get<std::string>();
    i.rank_by = j.at("rank_by").get<std::string>();
    i.total_runs = j.at("total_runs").get<std::size_t>();
    i.shard = j.at("shard").get<std::string>();
    i.runs_selected = j.at("runs_selected").get<std::size_t>();
    i.runs_recorded = j.at("runs_recorded").get<std::size_t>();
    i.complete = j.at("complete").get<bool>();
    if (j.contains("incomplete_runs")) i.incomplete_runs = j.at("incomplete_runs").get<std::vector<std::size_t>>();
    i.varied_keys = j.at("varied_keys").get<std::vector<std::string>>();
    i.common = j.at("common").get<std::vector<std::string>>();
    return i;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::vector<std::size_t> incompleteRuns(const SweepTable& table, const std::vector<std::size_t>& selected) {
  std::map<std::size_t, bool> whole;  // run index -> recorded ok or diverged
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& status = table.text(r, "status");
    whole[table.rowIndex(r)] = status == "ok" || status == "diverged";
  }
  std::vector<std::size_t> out;
  for (const std::size_t i : selected) {
    const auto it = whole.find(i);
    if (it == whole.end() || !it->second) out.push_back(i);
  }
  return out;
}

SweepTable mergeSweepTables(const std::vector<SweepTable>& tables, const std::vector<std::string>& sources) {
  if (tables.empty()) throw std::invalid_argument("merge: no results to merge");
  SweepTable out;
  out.columns = tables[0].columns;
  std::map<std::size_t, std::pair<std::vector<std::string>, std::string>> rows;  // index -> (row, source)
  for (size_t t = 0; t < tables.size(); ++t) {
    if (tables[t].columns != out.columns) {
      throw std::runtime_error(sources[t] + ": its columns differ from " + sources[0] + "'s; not the same sweep");
    }
    for (size_t r = 0; r < tables[t].rows.size(); ++r) {
      const size_t index = tables[t].rowIndex(r);
      auto it = rows.find(index);
      if (it == rows.end()) {
        rows.emplace(index, std::make_pair(tables[t].rows[r], sources[t]));
      } else if (it->second.first != tables[t].rows[r]) {
        throw std::runtime_error("run " + std::to_string(index) + " is recorded differently in " + it->second.second +
                                 " and " + sources[t]);
      }
    }
  }
  for (auto& [index, row] : rows) out.rows.push_back(std::move(row.first));
  return out;
}

}  // namespace vmsim
