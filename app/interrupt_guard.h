// Ctrl-C (SIGINT) and SIGTERM for the long commands (run, render, sweep): the first signal
// asks the work to stop cleanly (a flag the run loop polls at every control tick: what is
// finished gets written, nothing is left half-written); SA_RESETHAND makes a second one kill
// the process the default way. The handler only stores to a lock-free atomic and write(2)s.
#pragma once

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace vmsim::app {

inline std::atomic<bool> g_interrupted{false};
inline const char* g_interrupt_message = "";
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT flag must be lock-free");

inline void onInterrupt(int) {
  g_interrupted.store(true);
  (void)!::write(2, g_interrupt_message, std::strlen(g_interrupt_message));
}

// Installs the handlers for its lifetime; `message` (a string literal) is printed on the first
// signal.
class InterruptGuard {
 public:
  explicit InterruptGuard(const char* message) {
    g_interrupted.store(false);
    g_interrupt_message = message;
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const std::atomic<bool>* flag() const { return &g_interrupted; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace vmsim::app
