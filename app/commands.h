// The vmsim commands. Each adds its subcommand to the parser and returns the exit code:
// 0 success, 1 the run failed (diverged, or an output could not be written), 2 bad input.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/config/config.h"
#include "sim/model/model_cache.h"
#include "sim/plant.h"

namespace vmsim::app {

// kExitInterrupted: stopped by Ctrl-C / SIGTERM (128 + SIGINT, as shells report it).
enum ExitCode { kExitOk = 0, kExitRunFailed = 1, kExitBadInput = 2, kExitInterrupted = 130 };

// A registered command: run() is called when its subcommand was given.
using CommandRunner = std::function<int()>;

CommandRunner addRunCommand(CLI::App& app);
CommandRunner addCheckCommand(CLI::App& app);
CommandRunner addInspectCommand(CLI::App& app);
CommandRunner addBenchCommand(CLI::App& app);
CommandRunner addSchemaCommand(CLI::App& app);
CommandRunner addMjcfCommand(CLI::App& app);
CommandRunner addSweepCommand(CLI::App& app);
CommandRunner addMergeCommand(CLI::App& app);
CommandRunner addBenchSweepCommand(CLI::App& app);
CommandRunner addRenderCommand(CLI::App& app);  // app/cmd_render.cc
CommandRunner addPlotCommand(CLI::App& app);    // app/cmd_render.cc
CommandRunner addReplayCommand(CLI::App& app);  // app/cmd_replay.cc
CommandRunner addExportCommand(CLI::App& app);  // app/cmd_replay.cc

// Adds the repeatable `--set KEY=VALUE` option: one value per occurrence, so a positional
// argument after it is not taken as another override.
CLI::Option* addSetOption(CLI::App* cmd, std::vector<std::string>* sets, const std::string& help);

// Adds `--allow-large`: run even when the run-size preflight (core/config/run_size.h) refuses.
CLI::Option* addAllowLargeFlag(CLI::App* cmd, bool* allow);

// What `vmsim check` checks, before a run writes anything: the model, site and joints (the
// plant), the controller's gains and limits against zeta, and the run-size limits. `models`:
// where the compiled model is kept for the run that follows (it copies it instead of
// compiling the file again; nullptr: not kept); `report`: shown the checked plant.
void preflightRun(const Config& config, bool allow_large, ModelCache* models,
                  const std::function<void(const Plant&)>& report = {});

// Runs `body`, mapping ConfigError / invalid input to exit 2 and other errors to exit 1,
// with the message on stderr prefixed "vmsim <command>: error: ".
int guarded(const std::string& command, const std::function<int()>& body);

}  // namespace vmsim::app
