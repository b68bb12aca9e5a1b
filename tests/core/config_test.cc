// Config loading: the schema's defaults, overrides, and errors that name the place, the
// key, the value and what is allowed.
#include "core/config.h"

#include <gtest/gtest.h>

#include "tests/repo_path.h"

namespace vmsim {
namespace {

const std::string kMjcf = testing::repoPath("mjcf/planar2.xml");

Config load(const std::string& body, const std::vector<std::string>& sets = {}) {
  return loadConfigString("model:\n  mjcf: " + kMjcf + "\n" + body, "test.yaml", "/tmp", sets);
}

std::string errorOf(const std::string& body, const std::vector<std::string>& sets = {}) {
  try {
    load(body, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Config, DefaultsComeFromTheSchema) {
  const Config c = load("");
  EXPECT_EQ(c.controller.method, SolverMethod::Dls);
  EXPECT_EQ(c.sim.control_every, 5);
  EXPECT_DOUBLE_EQ(c.sim.timestep, 0.002);
  EXPECT_EQ(c.task, TaskSpace::Position);
  EXPECT_EQ(c.target.path, TargetPath::Circle);
  EXPECT_EQ(c.controller.gain, std::vector<double>{2.0});
}

// The typed structs' own defaults (what code that builds a Config or TargetSpec by hand
// gets) are the schema's: a config that sets nothing equals the default-constructed structs.
TEST(Config, TypedDefaultsEqualTheSchemaDefaults) {
  const Config c = load("");
  const SimConfig sim;
  EXPECT_EQ(c.sim.mode, sim.mode);
  EXPECT_EQ(c.sim.duration, sim.duration);
  EXPECT_EQ(c.sim.timestep, sim.timestep);
  EXPECT_EQ(c.sim.control_every, sim.control_every);
  EXPECT_EQ(c.sim.divergence_error, sim.divergence_error);
  const LowLevelConfig ll;
  EXPECT_EQ(c.low_level.kv, ll.kv);
  EXPECT_EQ(c.low_level.ki, ll.ki);
  EXPECT_EQ(c.low_level.gravity_compensation, ll.gravity_compensation);
  EXPECT_EQ(c.low_level.torque_limit, ll.torque_limit);
  const VehicleConfig v;
  EXPECT_EQ(c.vehicle.type, v.type);
  EXPECT_EQ(c.vehicle.body, v.body);
  EXPECT_EQ(c.vehicle.lock, v.lock);
  EXPECT_EQ(c.vehicle.wheel_radius, v.wheel_radius);
  EXPECT_EQ(c.vehicle.track_width, v.track_width);
  EXPECT_EQ(c.vehicle.wheel_ki, v.wheel_ki);
  EXPECT_EQ(c.vehicle.kv, v.kv);
  EXPECT_EQ(c.vehicle.ki, v.ki);
  const TargetSpec t;
  EXPECT_EQ(c.target.path, t.path);
  EXPECT_EQ(c.target.point, t.point);
  EXPECT_EQ(c.target.velocity, t.velocity);
  EXPECT_EQ(c.target.radius, t.radius);
  EXPECT_EQ(c.target.amplitude, t.amplitude);
  EXPECT_EQ(c.target.normal, t.normal);
  EXPECT_EQ(c.target.period, t.period);
  EXPECT_EQ(c.target.phase, t.phase);
  EXPECT_EQ(c.target.orientation, t.orientation);
  EXPECT_EQ(c.target.rpy, t.rpy);
  const ControllerConfig k;
  EXPECT_EQ(c.controller.method, k.method);
  EXPECT_EQ(c.controller.gain, k.gain);
  EXPECT_EQ(c.controller.feedforward, k.feedforward);
  EXPECT_EQ(c.controller.open_loop, k.open_loop);
  EXPECT_EQ(c.controller.speed_limit, k.speed_limit);
  EXPECT_EQ(c.controller.solver.damping, k.solver.damping);
  EXPECT_EQ(c.controller.solver.pinv_tolerance, k.solver.pinv_tolerance);
  EXPECT_EQ(c.controller.solver.singular_threshold, k.solver.singular_threshold);
  EXPECT_EQ(c.controller.solver.transpose_gain, k.solver.transpose_gain);
  const Config defaults;
  EXPECT_EQ(c.task, defaults.task);
  EXPECT_EQ(c.settle_threshold, defaults.settle_threshold);
  EXPECT_EQ(c.log_every, defaults.log_every);
  EXPECT_EQ(c.model.site, defaults.model.site);
}

TEST(Config, OverridesUseTheSameValidation) {
  const Config c = load("controller:\n  gain: 3\n", {"controller.gain=[1, 2, 3]", "sim.mode=dynamic"});
  EXPECT_EQ(c.controller.gain, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(c.sim.mode, SimMode::Dynamic);
  const std::string e = errorOf("", {"controller.gian=3"});
  EXPECT_NE(e.find("--set controller.gian=3"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'controller.gain'"), std::string::npos) << e;
  EXPECT_NE(errorOf("", {"controller.gain"}).find("expected KEY=VALUE"), std::string::npos);
}

TEST(Config, UnknownKeyNamesLineAndNearestKey) {
  const std::string e = errorOf("controller:\n  method: dls\n  dampnig: 0.1\n");
  EXPECT_NE(e.find("test.yaml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'controller.dampnig'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'controller.damping'"), std::string::npos) << e;
  const std::string s = errorOf("contoller:\n  gain: 1\n");
  EXPECT_NE(s.find("did you mean 'controller'"), std::string::npos) << s;
}

TEST(Config, WrongTypeAndRangeNameTheValueAndWhatIsAllowed) {
  std::string e = errorOf("sim:\n  duration: ten\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("'ten' is not a number [s]"), std::string::npos) << e;
  e = errorOf("sim:\n  timestep: -0.001\n");
  EXPECT_NE(e.find("out of range; allowed: > 0 and <= 0.1 [s]"), std::string::npos) << e;
  e = errorOf("controller:\n  method: pinverse\n");
  EXPECT_NE(e.find("choices are: inverse, pinv, transpose, dls, wdls"), std::string::npos) << e;
  e = errorOf("target:\n  point: [1, 2]\n");
  EXPECT_NE(e.find("expected 3 numbers"), std::string::npos) << e;
  e = errorOf("task:\n  space: planar\ncontroller:\n  gain: [1, 2, 3]\n");
  EXPECT_NE(e.find("needs a scalar or 2"), std::string::npos) << e;
  e = errorOf("sim:\n  control_every: 2.5\n");
  EXPECT_NE(e.find("not a whole number"), std::string::npos) << e;
  e = errorOf("controller:\n  feedforward: maybe\n");
  EXPECT_NE(e.find("not true or false"), std::string::npos) << e;
}

TEST(Config, ModelNeedsExactlyOneSourceAndAnExistingFile) {
  EXPECT_THROW(loadConfigString("sim:\n  duration: 1\n", "t.yaml", "/tmp"), ConfigError);
  try {
    loadConfigString("model:\n  mjcf: nowhere.xml\n", "t.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/nowhere.xml' does not exist"), std::string::npos) << e.what();
  }
}

TEST(Config, InlineDhTableIsParsedWithErrorsPerRow) {
  const Config c = loadConfigString("model:\n  dh:\n    - {type: revolute, a: 1}\n    - {type: prismatic, d: 0.2}\n", "t.yaml", "/tmp");
  ASSERT_EQ(c.model.dh.size(), 2u);
  EXPECT_EQ(c.model.dh[1].type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(c.model.dh[1].d, 0.2);
  try {
    loadConfigString("model:\n  dh:\n    - {type: revolute, alpah: 1}\n", "t.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'alpha'"), std::string::npos) << e.what();
  }
}

TEST(Config, YamlSyntaxErrorNamesLine) {
  try {
    loadConfigString("model: [\n", "bad.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos);
  }
}

TEST(Config, SchemaMarkdownListsEveryKey) {
  const std::string md = schemaMarkdown();
  for (const SchemaEntry& e : configSchema()) EXPECT_NE(md.find(std::string("`") + e.key + "`"), std::string::npos) << e.key;
}

}  // namespace
}  // namespace vmsim
