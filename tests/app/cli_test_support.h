// Runs the vmsim binary as a user would and captures what it prints and its exit code.
#pragma once

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/repo_path.h"

extern char** environ;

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

// Starts vmsim with `args` in the background: stdout to `stdout_fd` (/dev/null when -1),
// stderr to `stderr_path`, SIGINT and SIGTERM at their defaults even if this test runs with
// them ignored. The pid, or -1.
inline pid_t spawnVmsim(const std::vector<std::string>& args, const std::string& stderr_path, int stdout_fd = -1) {
  std::vector<std::string> full = {VMSIM_BINARY};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (stdout_fd >= 0)
    posix_spawn_file_actions_adddup2(&fa, stdout_fd, 1);
  else
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t def;
  sigemptyset(&def);
  sigaddset(&def, SIGINT);
  sigaddset(&def, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &def);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, VMSIM_BINARY, &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  return spawned == 0 ? pid : -1;
}

// How a background vmsim ended: exit_code when it exited, else the signal that killed it,
// or timed_out (then it was killed).
struct Ending {
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
};

// Waits up to `seconds` for `pid` to end.
inline Ending waitVmsim(pid_t pid, double seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  pid_t waited = 0;
  while ((waited = waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  Ending e;
  if (waited == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    e.timed_out = true;
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    e.exit_code = WEXITSTATUS(status);
  }
  return e;
}

// True once /proc/<pid>/status lists `sig` among the signals the process catches (SigCgt).
inline bool catchesSignal(pid_t pid, int sig) {
  FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/status").c_str(), "r");
  if (!f) return false;
  char line[256];
  unsigned long long mask = 0;
  while (std::fgets(line, sizeof(line), f)) {
    if (std::sscanf(line, "SigCgt: %llx", &mask) == 1) break;
  }
  std::fclose(f);
  return (mask >> (sig - 1)) & 1ull;
}

// Starts vmsim with `args` in the background (stdout to /dev/null, stderr to `stderr_path`),
// waits until `ready()` holds (polled every 20 ms, at most 60 s) and 100 ms more, sends SIGINT as a terminal's
// Ctrl-C would and returns the exit code (-1: it did not exit by itself within 60 s and was
// killed, or ready() never held, or a signal killed it).
inline int interruptVmsim(const std::vector<std::string>& args, const std::string& stderr_path,
                          const std::function<bool()>& ready) {
  const pid_t pid = spawnVmsim(args, stderr_path);
  if (pid < 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ready() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const bool was_ready = ready();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // well into the work
  kill(pid, SIGINT);
  const Ending e = waitVmsim(pid, 60);
  return was_ready ? e.exit_code : -1;
}

// True once `dir` holds a file whose name starts with `prefix` (e.g. the run's "log.csv.tmp").
inline bool hasFileStartingWith(const std::string& dir, const std::string& prefix) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// An empty directory <gtest temp dir>/vmsim_<prefix>_<name> (removed and made again).
inline std::string freshTempDir(const std::string& prefix, const std::string& name) {
  const std::string d = ::testing::TempDir() + "/vmsim_" + prefix + "_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The whole file, or "" if it cannot be read.
inline std::string readFileText(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0) text.append(buf, n);
    std::fclose(f);
  }
  return text;
}

}  // namespace vmsim::testing
