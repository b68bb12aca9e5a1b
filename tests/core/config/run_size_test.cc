// The run-size preflight: the counts against the formulas counted out by hand, and refusals
// that name each key with its line (or --set), lifted by allow_large.
#include "core/config/run_size.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

const std::string kMjcf = std::string(VMSIM_SOURCE_DIR) + "/mjcf/planar2.xml";

Config load(const std::string& sim, const std::vector<std::string>& sets = {}) {
  return loadConfigString("model:\n  mjcf: " + kMjcf + "\nsim:\n" + sim, "size.yaml", "/tmp", sets);
}

std::string refusal(const Config& c, int columns) {
  try {
    checkRunSize(c, columns, false);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunSize, CountsFollowFromDurationTimestepControlEveryAndLogEvery) {
  SimConfig sim;
  sim.duration = 10;
  sim.timestep = 0.002;
  sim.control_every = 5;  // control period 0.01 s: ticks at t = 0, 0.01, ..., 10 -> 1001
  const RunSize r = estimateRunSize(sim, 3, 20);
  EXPECT_EQ(r.control_ticks, 1001);
  EXPECT_EQ(r.physics_steps, 5000);  // 10 s / 0.002 s
  EXPECT_EQ(r.log_rows, 334);        // ticks 0, 3, ..., 999
  EXPECT_EQ(r.log_bytes, (334 + 1) * 20 * 25.0);
  EXPECT_EQ(estimateRunSize(sim, 1, 0).log_bytes, 0);  // no log written
}

TEST(RunSize, CountsDoNotOverflowForAbsurdValues) {
  SimConfig sim;
  sim.duration = 3600;
  sim.timestep = 1e-300;
  sim.control_every = 100000;
  const RunSize r = estimateRunSize(sim, 1, 30);
  EXPECT_DOUBLE_EQ(r.physics_steps, 3.6e303);
  EXPECT_GT(r.log_bytes, kLargeRunLogBytes);
}

TEST(RunSize, TheShippedDefaultsAreFarBelowTheLimits) {
  const Config c = load("  duration: 10\n");
  EXPECT_EQ(refusal(c, 100), "(no error)");
}

TEST(RunSize, TooManyPhysicsStepsNameTheKeysWithTheirLines) {
  const Config c = load("  duration: 3600\n  timestep: 1.0e-5\n");
  const std::string e = refusal(c, 20);
  // 3600 s / 1e-5 s = 3.6e8 physics steps > 1e8.
  EXPECT_NE(e.find("size.yaml:5:13: key 'sim.timestep': the run would take 3.6e+08 physics steps"), std::string::npos)
      << e;
  EXPECT_NE(e.find("size.yaml:4:13: key 'sim.duration' = 3600"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'sim.control_every' (default) = 5"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow-large"), std::string::npos) << e;
  EXPECT_NO_THROW(checkRunSize(c, 20, true));
}

TEST(RunSize, ALogOverFourGibIsRefusedNamingLogEvery) {
  // 3600 s at 1e-4 s, a tick per step: 3.6e7 ticks and steps (under 1e8), and with
  // 200 columns a log of 3.6e7 * 200 * 25 bytes = 167 GiB; every 50th tick is 3.4 GiB.
  const Config c = load("  duration: 3600\n  timestep: 1.0e-4\n  control_every: 1\n");
  const std::string e = refusal(c, 200);
  EXPECT_NE(e.find("log.csv would have 3.6e+07 rows of 200 columns, up to 168 GiB; the limit is 4 GiB"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("size.yaml:5:13: key 'sim.timestep'"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'output.log_every' (default) = 1"), std::string::npos) << e;
  const Config every50 = load("  duration: 3600\n  timestep: 1.0e-4\n  control_every: 1\n", {"output.log_every=50"});
  EXPECT_EQ(refusal(every50, 200), "(no error)");
  EXPECT_EQ(refusal(c, 0), "(no error)") << "no log written: only the step limit applies";
}

TEST(RunSize, AnOverrideIsNamedAsTheSetArgument) {
  const Config c = load("  duration: 3600\n", {"sim.timestep=1e-5"});
  const std::string e = refusal(c, 20);
  EXPECT_NE(e.find("--set sim.timestep=1e-5: key 'sim.timestep'"), std::string::npos) << e;
}

}  // namespace
}  // namespace vmsim
