#include "render/subprocess.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/io/abort_cleanup.h"

extern char** environ;

namespace vmsim::render {

std::string findExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    return access(name.c_str(), X_OK) == 0 ? name : std::string();
  }
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string dirs(path);
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(start, end - start);
    if (!dir.empty()) {
      std::string candidate = dir + "/" + name;
      struct stat st {};
      if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0) {
        return candidate;
      }
    }
    start = end + 1;
  }
  return {};
}

Subprocess::Subprocess(const std::vector<std::string>& argv, const std::string& purpose) {
  if (argv.empty()) throw std::runtime_error("Subprocess: empty command line");
  const std::string exe = findExecutable(argv[0]);
  if (exe.empty()) {
    throw std::runtime_error("'" + argv[0] + "' was not found on PATH; it is needed to " + purpose +
                             " (install it, e.g. apt-get install " + argv[0] + ")");
  }
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe2 failed: " + std::string(std::strerror(errno)));
  }
  stderr_fd_ = memfd_create("vmsim-subprocess-stderr", MFD_CLOEXEC);
  if (stderr_fd_ < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    throw std::runtime_error("memfd_create failed: " + std::string(std::strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd_, STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd_, STDOUT_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, pipe_only;
  sigemptyset(&none);
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &pipe_only);
  // Its own process group: a Ctrl-C on the terminal reaches vmsim, which stops the run and
  // lets the child finish the frames it got, instead of killing the child mid-file.
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, exe.c_str(), &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(pipe_fds[0]);
  if (rc != 0) {
    close(pipe_fds[1]);
    close(stderr_fd_);
    stderr_fd_ = -1;
    pid_ = -1;
    throw std::runtime_error("could not start '" + exe + "' to " + purpose + ": " + std::strerror(rc));
  }
  stdin_fd_ = pipe_fds[1];
  registerChildProcess(pid_);  // an abort (second Ctrl-C) kills it
}

namespace {

// Waits for the child to exit without reaping it, forgets it for the abort cleanup (its pid
// cannot be reused while it is a zombie, so the abort never kills another process), then
// reaps it. The wait status, or -1.
int reap(pid_t pid) {
  siginfo_t info{};
  while (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) < 0 && errno == EINTR) {
  }
  unregisterChildProcess(pid);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

}  // namespace

Subprocess::~Subprocess() {
  if (stdin_fd_ >= 0) close(stdin_fd_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    reap(pid_);
  }
  if (stderr_fd_ >= 0) close(stderr_fd_);
}

bool Subprocess::writeAll(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  // Block SIGPIPE in this thread so a dead child gives EPIPE instead of killing us.
  sigset_t pipe_only, old_mask;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_only, &old_mask);
  const auto* bytes = static_cast<const unsigned char*>(data);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok && !sigismember(&old_mask, SIGPIPE)) {
    // Consume the pending thread-directed SIGPIPE before unblocking it.
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &zero) > 0) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return ok;
}

int Subprocess::wait() {
  if (stdin_fd_ >= 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
  }
  if (pid_ <= 0) return -1;
  const int status = reap(pid_);
  pid_ = -1;
  // Keep the tail of the child's stderr for error messages.
  const off_t len = lseek(stderr_fd_, 0, SEEK_END);
  if (len > 0) {
    const off_t keep = len < 4096 ? len : 4096;
    stderr_text_.resize(static_cast<std::size_t>(keep));
    if (pread(stderr_fd_, stderr_text_.data(), stderr_text_.size(), len - keep) != keep) {
      stderr_text_.clear();
    }
    while (!stderr_text_.empty() && (stderr_text_.back() == '\n' || stderr_text_.back() == '\r')) {
      stderr_text_.pop_back();
    }
  }
  if (status == -1) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace vmsim::render
