#include <iostream>

#include "app/commands.h"
#include "core/config/config_schema.h"

namespace vmsim::app {

CommandRunner addSchemaCommand(CLI::App& app) {
  app.add_subcommand("schema", "Print the config reference (every key: type, default, unit, meaning) as Markdown");
  return [] {
    std::cout << schemaMarkdown();
    return kExitOk;
  };
}

}  // namespace vmsim::app
