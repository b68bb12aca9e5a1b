// Runs the vmsim binary as a user would and captures what it prints and its exit code.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace vmsim::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, stdout and stderr together; exit code -1 if it did not exit.
inline CommandResult runShell(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CommandResult runVmsim(const std::string& args) { return runShell(std::string(VMSIM_BINARY) + " " + args); }

inline std::string repoPath(const std::string& rel) { return std::string(VMSIM_SOURCE_DIR) + "/" + rel; }

}  // namespace vmsim::testing
