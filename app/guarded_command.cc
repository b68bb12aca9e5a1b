#include <iostream>
#include <stdexcept>

#include "app/commands.h"
#include "core/config/config_schema.h"

namespace vmsim::app {

CLI::Option* addSetOption(CLI::App* cmd, std::vector<std::string>* sets, const std::string& help) {
  return cmd->add_option("--set", *sets, help)->allow_extra_args(false)->type_name("KEY=VALUE");
}

CLI::Option* addAllowLargeFlag(CLI::App* cmd, bool* allow) {
  return cmd->add_flag("--allow-large", *allow,
                       "Run even when the run is larger than the limits (1e8 physics steps, 4 GiB of log.csv; "
                       "docs/reliability.md)");
}

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << "vmsim " << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "vmsim " << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "vmsim " << command << ": error: " << e.what() << "\n";
    return kExitRunFailed;
  }
}

}  // namespace vmsim::app
