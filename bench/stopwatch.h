// Wall-clock time for the benchmarks: the steady clock, in seconds.
#pragma once

#include <chrono>

namespace vmsim {

using BenchClock = std::chrono::steady_clock;

// Seconds from t0 to now.
inline double secondsSince(BenchClock::time_point t0) {
  return std::chrono::duration<double>(BenchClock::now() - t0).count();
}

}  // namespace vmsim
