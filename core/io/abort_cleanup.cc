#include "core/io/abort_cleanup.h"

#include <atomic>
#include <csignal>
#include <cstring>

#include <sys/wait.h>
#include <unistd.h>

namespace vmsim {
namespace {

// A slot's state word: generation << 2 | phase. Phases: 0 free, 1 being written, 2 ready.
// Every change bumps the generation, so a reader that sees the same word before and after
// copying the path has copied a path that did not change meanwhile.
constexpr unsigned kFree = 0, kBusy = 1, kReady = 2;
constexpr std::size_t kMaxPath = 4096;

struct FileSlot {
  std::atomic<unsigned> state{kFree};
  char path[kMaxPath];
};

FileSlot g_files[kAbortCleanupSlots];
std::atomic<pid_t> g_children[kAbortCleanupSlots];

unsigned phase(unsigned s) { return s & 3u; }
unsigned next(unsigned s, unsigned p) { return ((s >> 2) + 1) << 2 | p; }

}  // namespace

bool registerTemporaryFile(const std::string& path) noexcept {
  if (path.empty() || path.size() >= kMaxPath) return false;
  for (FileSlot& slot : g_files) {
    unsigned s = slot.state.load();
    if (phase(s) != kFree || !slot.state.compare_exchange_strong(s, next(s, kBusy))) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    slot.state.store(next(next(s, kBusy), kReady));
    return true;
  }
  return false;
}

void unregisterTemporaryFile(const std::string& path) noexcept {
  for (FileSlot& slot : g_files) {
    unsigned s = slot.state.load();
    if (phase(s) != kReady || std::strcmp(slot.path, path.c_str()) != 0) continue;
    if (slot.state.compare_exchange_strong(s, next(s, kFree))) return;
  }
}

bool registerChildProcess(pid_t pid) noexcept {
  for (std::atomic<pid_t>& c : g_children) {
    pid_t none = 0;
    if (c.compare_exchange_strong(none, pid)) return true;
  }
  return false;
}

void unregisterChildProcess(pid_t pid) noexcept {
  for (std::atomic<pid_t>& c : g_children) {
    pid_t p = pid;
    if (c.compare_exchange_strong(p, 0)) return;
  }
}

void cleanUpForAbort() noexcept {
  for (std::atomic<pid_t>& c : g_children) {
    const pid_t pid = c.load();
    if (pid > 0) ::kill(pid, SIGKILL);
  }
  for (std::atomic<pid_t>& c : g_children) {  // dead, not reaped: it creates no file after this
    const pid_t pid = c.load();
    siginfo_t info{};
    if (pid > 0) ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT);
  }
  char path[kMaxPath];
  for (FileSlot& slot : g_files) {
    const unsigned before = slot.state.load();
    if (phase(before) != kReady) continue;
    std::memcpy(path, slot.path, kMaxPath);
    path[kMaxPath - 1] = '\0';
    if (slot.state.load() == before) ::unlink(path);
  }
}

}  // namespace vmsim
