#include "core/config/run_size.h"

#include <cmath>
#include <sstream>

namespace vmsim {
namespace {

std::string approx(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string gib(double bytes) { return approx(bytes / (1024.0 * 1024 * 1024)) + " GiB"; }

}  // namespace

RunSize estimateRunSize(const SimConfig& sim, int log_every, int log_columns) {
  RunSize r;
  const double period = sim.timestep * sim.control_every;
  const double intervals = period > 0 ? std::round(sim.duration / period) : INFINITY;
  r.control_ticks = intervals + 1;
  r.physics_steps = intervals * sim.control_every;
  r.log_rows = std::floor(intervals / std::max(1, log_every)) + 1;
  r.log_bytes = log_columns > 0 ? (r.log_rows + 1) * log_columns * 25.0 : 0.0;
  return r;
}

void checkRunSize(const Config& c, int log_columns, bool allow_large) {
  if (allow_large) return;
  const RunSize r = estimateRunSize(c.sim, c.log_every, log_columns);
  const auto keys = [&c](std::initializer_list<const char*> names) {
    std::string s;
    for (const char* k : names) s += "\n  " + c.describeKey(k) + " = " + c.valueText(k);
    return s;
  };
  // The message starts at the first of the keys the file (or a --set) gives, for its line.
  const auto headline = [&c](std::initializer_list<const char*> names) {
    for (const char* k : names) {
      if (c.gives(k)) return c.describeKey(k);
    }
    return c.describeKey(*names.begin());
  };
  const std::string escape =
      "\nlower the size (larger sim.timestep or output.log_every, shorter sim.duration) "
      "or pass --allow-large (docs/reliability.md, Limits)";
  if (!(r.physics_steps <= kLargeRunPhysicsSteps)) {
    throw ConfigError(headline({"sim.timestep", "sim.duration", "sim.control_every"}) + ": the run would take " +
                      approx(r.physics_steps) + " physics steps (sim.duration / sim.timestep) and " +
                      approx(r.control_ticks) + " control ticks; the limit is " + approx(kLargeRunPhysicsSteps) +
                      " physics steps; set by:" + keys({"sim.duration", "sim.timestep", "sim.control_every"}) + escape);
  }
  if (!(r.log_bytes <= kLargeRunLogBytes)) {
    throw ConfigError(headline({"output.log_every", "sim.timestep", "sim.duration", "sim.control_every"}) +
                      ": log.csv would have " + approx(r.log_rows) + " rows of " + std::to_string(log_columns) +
                      " columns, up to " + gib(r.log_bytes) + "; the limit is " + gib(kLargeRunLogBytes) + "; set by:" +
                      keys({"sim.duration", "sim.timestep", "sim.control_every", "output.log_every"}) + escape);
  }
}

}  // namespace vmsim
