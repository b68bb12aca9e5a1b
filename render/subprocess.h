// A child process fed through its stdin (ffmpeg, gnuplot), spawned without a shell.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <sys/types.h>

namespace vmsim::render {

// Full path of `name` found on $PATH (executable regular file), or "" if absent.
std::string findExecutable(const std::string& name);

// A running child whose stdin is a pipe we write to and whose stderr is captured; it runs in
// its own process group (a terminal's Ctrl-C goes to vmsim only).
// Not copyable; the destructor kills and reaps a child that was not waited for.
class Subprocess {
 public:
  // argv[0] is looked up on $PATH; throws std::runtime_error naming `purpose` if missing.
  Subprocess(const std::vector<std::string>& argv, const std::string& purpose);
  ~Subprocess();
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  // Writes all `size` bytes to the child's stdin; false if the child closed it (EPIPE).
  // Safe from any thread: SIGPIPE is blocked and consumed for the calling thread.
  bool writeAll(const void* data, std::size_t size);

  // Closes stdin, waits for exit; returns the exit status (128+signal if killed).
  int wait();

  // What the child wrote to stderr (last 4 KiB), valid after wait().
  const std::string& stderrText() const { return stderr_text_; }

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;   // write end of the child's stdin pipe
  int stderr_fd_ = -1;  // memfd holding the child's stderr
  std::string stderr_text_;
};

}  // namespace vmsim::render
