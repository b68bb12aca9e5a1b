#include "sweep/sweep.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>

#include "core/config/config_schema.h"
#include "core/config/run_size.h"
#include "core/io/atomic_file.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "sim/model/model_cache.h"
#include "sweep/sweep_metrics.h"

namespace vmsim {
namespace fs = std::filesystem;

const char* const kSweepDirMarker = ".vmsim-sweep";

void checkSweepOutputDir(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError(dir + ": the sweep output directory is a file, not a directory; choose another --out");
  }
  if (fs::exists(fs::path(dir) / kSweepDirMarker, ec)) return;
  bool empty = true;  // but for the --out lock file (core/io/output_lock.h), which any vmsim may leave
  for (const auto& e : fs::directory_iterator(dir, ec)) empty = empty && e.path().filename() == OutputLock::kFileName;
  if (empty && !ec) return;
  throw ConfigError(dir + ": this directory holds files that vmsim did not write (it has no " + kSweepDirMarker +
                    " marker of a vmsim sweep output directory), so the sweep will not remove or overwrite "
                    "anything in it; give --out a new or empty directory");
}

void claimSweepOutputDir(const std::string& dir) {
  checkSweepOutputDir(dir);
  ensureDirectory(dir);
  const fs::path marker = fs::path(dir) / kSweepDirMarker;
  if (!fs::exists(marker)) {
    writeFileAtomically(marker.string(),
                        "This directory was created by vmsim for sweep outputs; vmsim may remove "
                        "and overwrite the files it writes here (results.csv, report.md, runs/, ...).\n");
  }
}

void writeSweepOutputs(const std::string& dir, const SweepTable& table, const SweepInfo& info, bool link_plot) {
  claimSweepOutputDir(dir);
  writeFileAtomically((fs::path(dir) / "results.csv").string(), sweepCsv(table));
  writeFileAtomically((fs::path(dir) / "report.md").string(), reportMarkdown(table, info, link_plot));
  writeFileAtomically((fs::path(dir) / "sweep.json").string(), sweepInfoJson(info));
}

namespace {

// True for a temporary file of vmsim's own in a sweep directory, "<output>.tmp.<pid>.<n>[.ext]"
// (core/io/atomic_file.h), whose process is gone (killed, it could not remove it).
bool isStaleTempFile(const std::string& name) {
  static const std::regex atomic(
      R"(^(log\.csv|summary\.json|config\.effective\.yaml|results\.csv|report\.md|sweep\.json|timing\.csv|progress\.csv|progress\.json|)"
      R"(\.vmsim-sweep|error_norm\.png|error_norm\.pdf|error_norm\.svg|path\.png|path\.pdf|path\.svg|tasks\.png|tasks\.pdf|)"
      R"(tasks\.svg)\.tmp\.([0-9]{1,9})\.[0-9]+(\.png|\.pdf|\.svg)?$)");
  std::smatch m;
  std::string pid_text;
  if (std::regex_match(name, m, atomic))
    pid_text = m[2].str();
  else
    return false;
  const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
  if (pid == ::getpid()) return false;
  return ::kill(pid, 0) != 0 && errno == ESRCH;  // a live writer (another vmsim) keeps its file
}

// Removes the temporary files that killed sweeps left in `dir` and in its runs/<index>/.
void removeStaleTempFiles(const std::string& dir) {
  std::error_code ec;
  auto sweepDir = [&](const fs::path& d) {
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.is_regular_file(ec) && isStaleTempFile(e.path().filename().string())) fs::remove(e.path(), ec);
    }
  };
  sweepDir(dir);
  const fs::path runs = fs::path(dir) / "runs";
  if (!fs::is_directory(runs, ec)) return;
  static const std::regex run_dir("^[0-9]{4,}$");
  for (const auto& e : fs::directory_iterator(runs, ec)) {
    if (e.is_directory(ec) && std::regex_match(e.path().filename().string(), run_dir)) sweepDir(e.path());
  }
}

// The journal of finished runs (see sweep.h).
struct Progress {
  fs::path csv, json;
  explicit Progress(const std::string& dir)
      : csv(fs::path(dir) / "progress.csv"), json(fs::path(dir) / "progress.json") {}
};

std::string progressJson(const SweepSpec& spec, const Shard& shard) {
  nlohmann::ordered_json j;
  j["format"] = "vmsim-sweep-progress-1";
  j["fingerprint"] = spec.fingerprint;
  j["shard"] = shard.text();
  j["total_runs"] = spec.runs.size();
  return j.dump(2) + "\n";
}

// The runs an interrupted sweep into `dir` finished (status ok or diverged: a rerun ends the
// same way), or an empty table. A failed run (an exception: most often an output that could
// not be written, a full disk) and a cancelled one are run again. A final row cut short by a
// kill is dropped. Throws ConfigError when the progress
// is of another sweep or shard.
SweepTable readProgress(const Progress& p, const SweepSpec& spec, const Shard& shard,
                        const std::vector<std::string>& run_metrics) {
  SweepTable done;
  done.columns = sweepColumns(spec.varied_keys, run_metrics);
  if (!fs::exists(p.json) || !fs::exists(p.csv)) return done;
  std::string json_text;
  readTextFile(p.json.string(), &json_text);  // unreadable: not parsed, refused below
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded() || j.value("fingerprint", "") != spec.fingerprint || j.value("shard", "") != shard.text()) {
    throw ConfigError(p.json.string() + ": the progress in this directory is of another sweep or shard (fingerprint " +
                      (j.is_discarded() ? std::string("?") : j.value("fingerprint", "?")) + ", shard " +
                      (j.is_discarded() ? std::string("?") : j.value("shard", "?")) + "; this is " + spec.fingerprint +
                      ", shard " + shard.text() +
                      "): resume it with the same sweep file, --set and --shard, or "
                      "run without --resume to start over");
  }
  std::string text;
  if (!readTextFile(p.csv.string(), &text, kMaxSweepTableBytes)) return done;
  SweepTable t;
  for (;;) {  // while it does not parse, drop the last line: a row cut short by the kill
    try {
      t = parseSweepCsv(text, p.csv.string());
      break;
    } catch (const std::runtime_error&) {
      const size_t keep = text.size() > 1 ? text.rfind('\n', text.size() - 2) : std::string::npos;
      if (keep == std::string::npos) return done;
      text.resize(keep + 1);
    }
  }
  if (t.columns != done.columns) return done;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string status = t.text(r, "status");
    if ((status == "ok" || status == "diverged") && t.rowIndex(r) < spec.runs.size()) done.rows.push_back(t.rows[r]);
  }
  return done;
}

// This shard's runs: their configs, each loaded and checked before anything runs (all
// shards see the same errors), and each one's values of the varied keys (results.csv cells).
struct ShardJobs {
  std::vector<SweepJob> jobs;                           // in index order
  std::vector<std::vector<std::string>> varied_values;  // per job, in spec.varied_keys order
};

ShardJobs loadShardJobs(const SweepSpec& spec, const Shard& shard) {
  ShardJobs s;
  for (const SweepRun& run : spec.runs) {
    Config c = loadSweepRunConfig(spec, run);
    if (!shard.contains(run.index)) continue;
    std::vector<std::string> values;
    for (const std::string& key : spec.varied_keys) values.push_back(configValueText(c, key));
    s.varied_values.push_back(std::move(values));
    s.jobs.push_back({run.index, std::move(c)});
  }
  return s;
}

// Resume (settings.resume with an output directory): takes out of `todo` the runs an earlier,
// interrupted try finished, and returns their rows (else an empty table).
SweepTable leaveOutFinished(const Progress& progress, const SweepSpec& spec, const SweepSettings& settings,
                            const std::vector<std::string>& run_metrics, ShardJobs* todo) {
  SweepTable resumed;
  resumed.columns = sweepColumns(spec.varied_keys, run_metrics);
  if (!settings.resume || settings.out_dir.empty()) return resumed;
  resumed = readProgress(progress, spec, settings.shard, run_metrics);
  std::vector<bool> finished(spec.runs.size(), false);
  for (size_t r = 0; r < resumed.rows.size(); ++r) finished[resumed.rowIndex(r)] = true;
  ShardJobs left;
  for (size_t i = 0; i < todo->jobs.size(); ++i) {
    if (finished[todo->jobs[i].index]) continue;
    left.jobs.push_back(std::move(todo->jobs[i]));
    left.varied_values.push_back(std::move(todo->varied_values[i]));
  }
  *todo = std::move(left);
  return resumed;
}

// The sweep's run metrics (sweep_metrics.h): the union over all its runs, of every shard (so
// that shards and merge agree), each run probed with one control tick (sim.duration 0). A run
// that cannot start adds none (the preflight reports it, or the run fails as it always would).
std::vector<std::string> probeRunMetrics(const SweepSpec& spec, int threads) {
  std::vector<std::vector<std::string>> per_run(spec.runs.size());
  ModelCache models;
  parallelFor(spec.runs.size(), threads, nullptr, [&](std::size_t i) {
    try {
      Config c = loadSweepRunConfig(spec, spec.runs[i]);
      c.sim.duration = 0;
      RunMetricsObserver probe;
      RunOptions o;
      o.models = &models;
      o.observers.push_back(&probe);
      runExperiment(c, o);
      per_run[i] = probe.names();
    } catch (const std::exception&) {
      per_run[i].clear();
    }
  });
  std::vector<std::string> all;
  for (const std::vector<std::string>& names : per_run) uniteMetricNames(&all, names);
  return all;
}

// Preflight: the plant, the solver and one control tick of each run (sim.duration 0), and
// its run size, so a bad site, joint or solver setting is an error before any run (the runs
// would fail the same way). Throws ConfigError or std::runtime_error naming the run.
void preflightJobs(const SweepSpec& spec, const std::vector<SweepJob>& jobs, const SweepSettings& settings,
                   int threads) {
  ModelCache models;  // each distinct model compiled once, as the runs do
  parallelFor(jobs.size(), threads, settings.cancel, [&](std::size_t i) {
    Config c = jobs[i].config;
    c.sim.duration = 0;
    const SweepRun& run = spec.runs[jobs[i].index];
    try {
      RunOptions o;
      o.models = &models;
      const RunResult probe = runExperiment(c, o);
      checkRunSize(jobs[i].config, settings.write_logs ? probe.log_column_count : 0, settings.allow_large);
    } catch (const ConfigError& e) {
      throw ConfigError(spec.path + ": run " + std::to_string(run.index) + " (" + run.label + "): " + e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error(spec.path + ": run " + std::to_string(run.index) + " (" + run.label +
                               ") cannot start: " + e.what());
    }
  });
}

// Makes settings.out_dir ready for the runs: claimed and locked (out->lock), the stale files
// of killed tries and an earlier sweep's outputs removed, the progress journal started with
// the resumed rows. Returns the journal (progress.csv), open for appending.
std::ofstream startOutputDir(const SweepSpec& spec, const SweepSettings& settings, const Progress& progress,
                             const SweepTable& resumed, SweepOutcome* out) {
  claimSweepOutputDir(settings.out_dir);  // only a directory of ours has files removed below
  // The lock on it: a second vmsim (or shard) on the same --out is refused (exit 2).
  out->lock = std::make_shared<const OutputLock>(settings.out_dir);
  removeStaleTempFiles(settings.out_dir);  // of a killed try (resume keeps runs/ otherwise)
  // An earlier sweep's outputs in the same directory must not pass for this one's (if this
  // sweep is killed before it writes, or writes no plot or logs).
  std::error_code ec;
  for (const char* f : {"results.csv", "report.md", "sweep.json", "timing.csv", "error_norm.png", "error_norm.pdf",
                        "error_norm.svg", "path.png", "path.pdf", "path.svg", "tasks.png", "tasks.pdf", "tasks.svg"}) {
    fs::remove(fs::path(settings.out_dir) / f, ec);
  }
  if (!settings.resume) fs::remove_all(fs::path(settings.out_dir) / "runs", ec);  // resumed runs keep their logs
  writeFileAtomically(progress.json.string(), progressJson(spec, settings.shard));
  writeFileAtomically(progress.csv.string(), sweepCsv(resumed));  // the header and the resumed rows
  std::ofstream journal(progress.csv, std::ios::binary | std::ios::app);
  if (!journal) throw std::runtime_error(progress.csv.string() + ": cannot open for appending");
  return journal;
}

// Runs the jobs into out->records, out->wall_time [s], out->cancelled (and out->runs_dir with
// settings.write_logs): each finished run's row appended to `journal` when it is open (but for
// cancelled ones), and reported to settings.on_run_done counting the resumed runs too.
void runJobs(const SweepSpec& spec, const SweepSettings& settings, const ShardJobs& todo,
             const std::vector<std::string>& run_metrics, std::size_t selected, std::ofstream* journal,
             SweepOutcome* out) {
  std::vector<std::size_t> position(spec.runs.size(), 0);  // run index -> position in todo
  for (size_t i = 0; i < todo.jobs.size(); ++i) position[todo.jobs[i].index] = i;
  SweepRunnerOptions ro;
  ro.allow_large = settings.allow_large;
  ro.jobs = out->jobs;
  ro.cancel = settings.cancel;
  ro.on_run_done = [&](const SweepRunRecord& r, std::size_t done, std::size_t) {
    if (journal->is_open() && r.status != "cancelled") {
      const std::string csv = sweepCsv(makeSweepTable(spec, {r}, {todo.varied_values[position[r.index]]}, run_metrics));
      *journal << csv.substr(csv.find('\n') + 1) << std::flush;  // the row without the header
    }
    if (settings.on_run_done) settings.on_run_done(r, out->resumed + done, selected);
  };
  if (!settings.out_dir.empty() && settings.write_logs) {
    out->runs_dir = (fs::path(settings.out_dir) / "runs").string();
    ensureDirectory(out->runs_dir);
    ro.runs_dir = out->runs_dir;
  }
  const auto start = std::chrono::steady_clock::now();
  out->records = runSweepJobs(todo.jobs, ro);
  out->wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out->cancelled = settings.cancel && settings.cancel->load();
}

// sweep.json's description of the outcome; complete: every selected run recorded ok or diverged.
SweepInfo sweepInfo(const SweepSpec& spec, const SweepSettings& settings, std::size_t selected,
                    const SweepOutcome& out) {
  SweepInfo info;
  info.name = spec.name;
  info.sweep_file = spec.path;
  info.base = spec.base_written;
  info.fingerprint = spec.fingerprint;
  info.rank_by = spec.rank_by;
  info.total_runs = spec.runs.size();
  info.shard = settings.shard.text();
  info.runs_selected = selected;
  info.runs_recorded = out.table.rows.size();
  info.varied_keys = spec.varied_keys;
  for (const SweepOverride& o : spec.common) info.common.push_back(o.assignment());
  std::vector<std::size_t> shard_runs;
  for (const SweepRun& r : spec.runs) {
    if (settings.shard.contains(r.index)) shard_runs.push_back(r.index);
  }
  info.incomplete_runs = incompleteRuns(out.table, shard_runs);
  info.complete = info.incomplete_runs.empty();
  return info;
}

// timing.csv: the started runs' wall time [s] and MuJoCo memory [bytes] (vary between runs).
std::string timingCsv(const std::vector<SweepRunRecord>& records) {
  std::string timing = "index,status,wall_time_s,model_bytes\n";
  for (const SweepRunRecord& r : records) {
    if (!r.started()) continue;
    timing += std::to_string(r.index) + "," + r.status + "," + formatNumber(r.wall_time) + "," +
              std::to_string(r.model_bytes) + "\n";
  }
  return timing;
}

// Writes the outputs into settings.out_dir (results.csv, report.md, sweep.json, timing.csv),
// closes the journal, and removes the progress once nothing is left to resume (failed runs:
// --resume reruns them).
void finishOutputDir(const SweepSettings& settings, const Progress& progress, const SweepOutcome& out,
                     std::ofstream* journal) {
  writeSweepOutputs(settings.out_dir, out.table, out.info, settings.link_plot);
  writeFileAtomically((fs::path(settings.out_dir) / "timing.csv").string(), timingCsv(out.records));
  journal->close();
  if (out.info.complete) {  // no failed, cancelled or missing run: nothing to resume
    std::error_code ec;
    fs::remove(progress.csv, ec);
    fs::remove(progress.json, ec);
  }
}

}  // namespace

SweepOutcome runSweep(const SweepSpec& spec, const SweepSettings& settings) {
  if (!settings.out_dir.empty()) checkSweepOutputDir(settings.out_dir);  // before any run, nothing written yet
  // 1. Every run's config, validated before anything runs (all shards see the same errors).
  ShardJobs todo = loadShardJobs(spec, settings.shard);
  const std::size_t selected = todo.jobs.size();
  // The metrics of this sweep's runs: rank_by must be one of them.
  const std::vector<std::string> run_metrics = probeRunMetrics(spec, effectiveJobs(settings.jobs));
  std::vector<std::string> metrics;
  for (const SweepMetric& m : sweepMetrics()) metrics.push_back(m.name);
  metrics.insert(metrics.end(), run_metrics.begin(), run_metrics.end());
  checkRankBy(spec, metrics);

  // 2. Resume: leave out the runs an earlier, interrupted try finished.
  const Progress progress(settings.out_dir);
  const SweepTable resumed = leaveOutFinished(progress, spec, settings, run_metrics, &todo);
  SweepOutcome out;
  out.resumed = resumed.rows.size();
  out.jobs = std::max(1, std::min(effectiveJobs(settings.jobs), static_cast<int>(todo.jobs.size())));

  // 3. Preflight: one control tick of each run, so a bad run is an error before any run.
  if (settings.preflight) preflightJobs(spec, todo.jobs, settings, out.jobs);

  // 4. The runs, journaled to progress.csv as they finish.
  std::ofstream journal;
  if (!settings.out_dir.empty()) journal = startOutputDir(spec, settings, progress, resumed, &out);
  runJobs(spec, settings, todo, run_metrics, selected, &journal, &out);

  // 5. The deterministic outputs.
  out.table = makeSweepTable(spec, out.records, todo.varied_values, run_metrics);
  if (!resumed.rows.empty()) out.table = mergeSweepTables({resumed, out.table}, {progress.csv.string(), "this run"});
  out.info = sweepInfo(spec, settings, selected, out);
  if (!settings.out_dir.empty()) finishOutputDir(settings, progress, out, &journal);
  return out;
}

}  // namespace vmsim
