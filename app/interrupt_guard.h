// Ctrl-C (SIGINT) and SIGTERM. main() installs the handler first thing, so no signal finds
// the default action (which exited 143 on SIGTERM and left temporary files):
//  - outside a long command's InterruptGuard (start-up, short commands): vmsim aborts at once,
//    exit 130;
//  - inside one (run, render, sweep), the first signal asks the work to stop cleanly (a flag
//    the run loop polls at every control tick: what is finished gets written, nothing is left
//    half-written); a second one aborts at once, exit 130.
// An abort kills the child processes and removes the temporary files being written
// (core/io/abort_cleanup.h). The handler only touches lock-free atomics and calls write(2),
// kill(2), unlink(2) and _exit(2), all async-signal-safe.
#pragma once

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

#include "core/io/abort_cleanup.h"

namespace vmsim::app {

inline std::atomic<bool> g_interrupted{false};   // a stop was asked for
inline std::atomic<bool> g_stop_cleanly{false};  // an InterruptGuard is in place
inline std::atomic<const char*> g_interrupt_message{""};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT flag must be lock-free");
static_assert(std::atomic<const char*>::is_always_lock_free, "the message pointer must be lock-free");

inline void onInterrupt(int) {
  if (g_stop_cleanly.load() && !g_interrupted.exchange(true)) {
    const char* m = g_interrupt_message.load();
    (void)!::write(2, m, std::strlen(m));
    return;
  }
  cleanUpForAbort();
  static const char aborted[] = "\nvmsim: interrupted; aborted\n";
  (void)!::write(2, aborted, sizeof(aborted) - 1);
  ::_exit(130);  // kExitInterrupted
}

// Installs onInterrupt for SIGINT and SIGTERM (first thing in main).
inline void installInterruptHandler() {
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);  // one handler at a time
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// For its lifetime the first signal stops the work cleanly (flag()); `message` (a string
// literal) is printed when it arrives.
class InterruptGuard {
 public:
  explicit InterruptGuard(const char* message) {
    g_interrupt_message.store(message);
    g_stop_cleanly.store(true);
  }
  ~InterruptGuard() { g_stop_cleanly.store(false); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const std::atomic<bool>* flag() const { return &g_interrupted; }
  // A signal arrived (the work may have finished before it saw the flag).
  bool interrupted() const { return g_interrupted.load(); }
};

}  // namespace vmsim::app
