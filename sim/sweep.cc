#include "sim/sweep.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>

#include "core/number_format.h"
#include "sim/atomic_file.h"
#include "sim/sweep_metrics.h"

namespace vmsim {
namespace fs = std::filesystem;

void writeSweepOutputs(const std::string& dir, const SweepTable& table, const SweepInfo& info, bool link_plot) {
  ensureDirectory(dir);
  writeFileAtomically((fs::path(dir) / "results.csv").string(), sweepCsv(table));
  writeFileAtomically((fs::path(dir) / "report.md").string(), reportMarkdown(table, info, link_plot));
  writeFileAtomically((fs::path(dir) / "sweep.json").string(), sweepInfoJson(info));
}

SweepOutcome runSweep(const SweepSpec& spec, const SweepSettings& settings) {
  // 1. Every run's config, validated before anything runs (all shards see the same errors).
  std::vector<SweepJob> jobs;
  std::vector<std::vector<std::string>> varied_values;
  for (const SweepRun& run : spec.runs) {
    Config c = loadSweepRunConfig(spec, run);
    if (!settings.shard.contains(run.index)) continue;
    std::vector<std::string> values;
    for (const std::string& key : spec.varied_keys) values.push_back(configValueText(c, key));
    varied_values.push_back(std::move(values));
    jobs.push_back({run.index, std::move(c)});
  }
  SweepOutcome out;
  out.jobs = std::max(1, std::min(effectiveJobs(settings.jobs), static_cast<int>(jobs.size())));

  // 2. Preflight: the plant, the solver and one control tick of each run, so a bad site,
  //    joint or solver setting is an error before any run (the runs would fail the same way).
  if (settings.preflight) {
    parallelFor(jobs.size(), out.jobs, settings.cancel, [&](std::size_t i) {
      Config c = jobs[i].config;
      c.sim.duration = 0;
      const SweepRun& run = spec.runs[jobs[i].index];
      try {
        runExperiment(c, RunOptions{});
      } catch (const ConfigError& e) {
        throw ConfigError(spec.path + ": run " + std::to_string(run.index) + " (" + run.label + "): " + e.what());
      } catch (const std::exception& e) {
        throw std::runtime_error(spec.path + ": run " + std::to_string(run.index) + " (" + run.label +
                                 ") cannot start: " + e.what());
      }
    });
  }

  // 3. The runs.
  SweepRunnerOptions ro;
  ro.jobs = out.jobs;
  ro.cancel = settings.cancel;
  ro.on_run_done = settings.on_run_done;
  if (!settings.out_dir.empty()) {
    // An earlier sweep's outputs in the same directory must not pass for this one's (if this
    // sweep is killed before it writes, or writes no plot or logs).
    ensureDirectory(settings.out_dir);
    std::error_code ec;
    for (const char* f : {"results.csv", "report.md", "sweep.json", "timing.csv", "error_norm.png"}) {
      fs::remove(fs::path(settings.out_dir) / f, ec);
    }
    fs::remove_all(fs::path(settings.out_dir) / "runs", ec);
  }
  if (!settings.out_dir.empty() && settings.write_logs) {
    out.runs_dir = (fs::path(settings.out_dir) / "runs").string();
    ensureDirectory(out.runs_dir);
    ro.runs_dir = out.runs_dir;
  }
  const auto start = std::chrono::steady_clock::now();
  out.records = runSweepJobs(jobs, ro);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cancelled = settings.cancel && settings.cancel->load();

  // 4. The deterministic outputs.
  out.table = makeSweepTable(spec, out.records, varied_values);
  SweepInfo& info = out.info;
  info.name = spec.name;
  info.sweep_file = spec.path;
  info.base = spec.base_written;
  info.fingerprint = spec.fingerprint;
  info.rank_by = spec.rank_by;
  info.total_runs = spec.runs.size();
  info.shard = settings.shard.text();
  info.runs_selected = jobs.size();
  info.runs_recorded = out.table.rows.size();
  info.varied_keys = spec.varied_keys;
  for (const SweepOverride& o : spec.common) info.common.push_back(o.assignment());
  bool any_cancelled = false;
  for (const SweepRunRecord& r : out.records) any_cancelled = any_cancelled || r.status == "cancelled";
  info.complete = info.runs_recorded == info.runs_selected && !any_cancelled;
  if (!settings.out_dir.empty()) {
    writeSweepOutputs(settings.out_dir, out.table, info, settings.link_plot);
    std::string timing = "index,status,wall_time_s,model_bytes\n";
    for (const SweepRunRecord& r : out.records) {
      if (!r.started()) continue;
      timing += std::to_string(r.index) + "," + r.status + "," + formatNumber(r.wall_time) + "," + std::to_string(r.model_bytes) + "\n";
    }
    writeFileAtomically((fs::path(settings.out_dir) / "timing.csv").string(), timing);
  }
  return out;
}

}  // namespace vmsim
