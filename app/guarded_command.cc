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

namespace {

constexpr std::size_t kLongMessage = 2000;  // [characters] an error line beyond this quotes a huge value

// The message as one bounded line, whatever value a thrower quoted whole (a 1 MB name from the
// model's readers): in a message over kLongMessage characters each quoted '...' part over 200
// characters is cut as clipForMessage cuts it, then the middle of what is still too long.
std::string boundedMessage(const std::string& what) {
  if (what.size() <= kLongMessage) return what;
  std::string out;
  for (std::size_t at = 0; at < what.size();) {
    const std::size_t open = what.find('\'', at);
    const std::size_t close = open == std::string::npos ? std::string::npos : what.find('\'', open + 1);
    if (close == std::string::npos) {
      out += what.substr(at);
      break;
    }
    const std::string quoted = what.substr(open + 1, close - open - 1);
    out += what.substr(at, open + 1 - at) + (quoted.size() > 200 ? clipForMessage(quoted) : quoted) + "'";
    at = close + 1;
  }
  if (out.size() <= kLongMessage) return out;
  return out.substr(0, kLongMessage - 300) + " ... (" + std::to_string(out.size()) + " characters) ... " +
         out.substr(out.size() - 200);
}

int report(const std::string& command, const char* what, int code) {
  std::cerr << "vmsim " << command << ": error: " << boundedMessage(what) << "\n";
  return code;
}

}  // namespace

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    return report(command, e.what(), kExitBadInput);
  } catch (const std::invalid_argument& e) {
    return report(command, e.what(), kExitBadInput);
  } catch (const std::exception& e) {
    return report(command, e.what(), kExitRunFailed);
  }
}

}  // namespace vmsim::app
