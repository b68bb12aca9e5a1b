#include "core/io/output_lock.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/config/config_error.h"

namespace vmsim {
namespace fs = std::filesystem;

namespace {

// The pid the holder wrote into the lock file, or "" when unreadable.
std::string holderPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.find_first_not_of("0123456789") == std::string::npos ? s : "";
}

}  // namespace

bool isStaleTempName(const std::string& name) {
  // "<base>.tmp.<pid>.<n>" (core/io/atomic_file.h), base log.csv or summary.json: what vmsim run/render write.
  const size_t at = name.rfind(".tmp.");
  if (at == std::string::npos) return false;
  const std::string base = name.substr(0, at);
  if (base != "log.csv" && base != "summary.json") return false;
  const std::string rest = name.substr(at + 5);
  const size_t dot = rest.find('.');
  if (dot == 0 || dot == std::string::npos || dot > 9 || dot + 1 == rest.size()) return false;
  if (rest.find_first_not_of("0123456789.") != std::string::npos || rest.find('.', dot + 1) != std::string::npos)
    return false;
  const pid_t pid = static_cast<pid_t>(std::stol(rest.substr(0, dot)));
  return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;  // its writer is gone
}

OutputLock::OutputLock(const std::string& dir, const std::string& named_as) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw ConfigError(named_as + " " + dir +
                      ": exists and is not a directory; give a directory (it is created when missing)");
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error(dir + ": cannot create the output directory" + (ec ? ": " + ec.message() : ""));
  }
  const std::string path = (fs::path(dir) / kFileName).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string pid = holderPid(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw ConfigError(named_as + " " + dir + ": another vmsim process" + (pid.empty() ? "" : " (pid " + pid + ")") +
                        " is writing this directory (it holds " + path + "); wait for it to finish" +
                        (named_as == "--out" ? " or give another --out" : ""));
    }
    throw std::runtime_error(path + ": cannot lock: " + std::strerror(err));
  }
  // Who holds it, for the refusal message of a second process (best effort).
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (isStaleTempName(e.path().filename().string()) && e.is_regular_file(ec)) fs::remove(e.path(), ec);
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace vmsim
