// vmsim: resolved-rate motion control of vehicle-manipulator systems in MuJoCo.
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "app/interrupt_guard.h"
#include "core/version.h"
#include "sim/model/mujoco_model.h"

namespace {

// The handler is installed before the shared libraries' constructors run: the executable's
// .preinit_array runs first (after the dynamic loader maps and relocates the libraries), and
// those constructors (LLVM's, under OSMesa) take tens of milliseconds before main, in which a
// Ctrl-C would otherwise kill vmsim by the default action.
void installInterruptHandlerBeforeTheLibraries(int, char**, char**) { vmsim::app::installInterruptHandler(); }
__attribute__((section(".preinit_array"),
               used)) void (*const kInstallFirst)(int, char**, char**) = installInterruptHandlerBeforeTheLibraries;

}  // namespace

int main(int argc, char** argv) {
  using namespace vmsim::app;
  installInterruptHandler();  // again (idempotent): a signal at start-up exits 130, not by its default action
  CLI::App app{
      "vmsim: resolved-rate motion control of vehicle-manipulator systems, simulated in MuJoCo.\n"
      "Exit codes: 0 success, 1 the run failed (diverged / output not written), 2 bad input, 130 interrupted\n"
      "(Ctrl-C or SIGTERM)."};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       std::string("vmsim ") + vmsim::buildVersion() + " (MuJoCo " + vmsim::mujocoVersion() + ")");
  std::vector<std::pair<CLI::App*, CommandRunner>> commands;
  auto add = [&](CommandRunner (*adder)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    CommandRunner r = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], r);
  };
  add(addRunCommand);
  add(addCheckCommand);
  add(addInspectCommand);
  add(addBenchCommand);
  add(addSchemaCommand);
  add(addMjcfCommand);
  add(addSweepCommand);
  add(addMergeCommand);
  add(addBenchSweepCommand);
  add(addRenderCommand);
  add(addPlotCommand);
  add(addReplayCommand);
  add(addExportCommand);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  for (auto& [sub, run] : commands) {
    if (sub->parsed()) return run();
  }
  return kExitBadInput;
}
