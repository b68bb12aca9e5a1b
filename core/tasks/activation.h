// The activation of an inequality (set-based) task's row over its margin (docs/task_priority.md):
// with s = how far into the margin the row is, as a fraction of the margin (0 at the margin's
// outer edge, 1 at the bound itself),
//   a(s) = 0 for s <= 0,   (1 - cos(pi s)) / 2 for 0 < s < 1,   1 for s >= 1,
// smooth (C^1: a' = 0 at both ends), so a row enters and leaves the stack with zero weight.
#pragma once

#include <cmath>

namespace vmsim {

inline double smoothActivation(double s) {
  if (!(s > 0)) return 0.0;
  if (s >= 1) return 1.0;
  return 0.5 * (1.0 - std::cos(M_PI * s));
}

}  // namespace vmsim
