// Config loading: the schema's defaults, overrides, and errors that name the place, the
// key, the value and what is allowed.
#include "core/config/config.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/control/rate_controller.h"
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
// A key the file does not give is named at the line of the section that would hold it (or
// the document's start where the whole section is absent), so every message has file:line.
TEST(Config, ADefaultKeyIsNamedAtItsSectionsLine) {
  const Config c =
      loadConfigString("model:\n  dh:\n    - {type: revolute, a: 1}\nsim:\n  duration: 1\n", "t.yaml", "/tmp");
  EXPECT_EQ(c.describeKey("sim.duration"), "t.yaml:5:13: key 'sim.duration'");
  EXPECT_EQ(c.describeKey("sim.timestep"), "t.yaml:5:3: in section 'sim': key 'sim.timestep' (default)");
  EXPECT_EQ(c.describeKey("model.site"), "t.yaml:2:3: in section 'model': key 'model.site' (default)");
  EXPECT_EQ(c.describeKey("target.radius"), "t.yaml:1:1: key 'target.radius' (default)");
}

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
  EXPECT_EQ(c.controller.priority, k.priority);
  EXPECT_EQ(c.controller.joint_limits, k.joint_limits);
  EXPECT_EQ(c.low_level.drive, ll.drive);
  // the control core's own parameter structs (core/control/rate_controller.h)
  const RateControllerSettings rc;
  EXPECT_EQ(c.task, rc.task);
  EXPECT_EQ(c.controller.method, rc.method);
  EXPECT_EQ(c.controller.gain, std::vector<double>(rc.gain.data(), rc.gain.data() + rc.gain.size()));
  EXPECT_EQ(c.controller.feedforward, rc.feedforward);
  EXPECT_EQ(c.controller.open_loop, rc.open_loop);
  EXPECT_EQ(c.controller.priority, rc.priority);
  EXPECT_EQ(c.controller.joint_limits, rc.range_guarantee);
  const SolverOptions so;
  EXPECT_EQ(c.controller.solver.damping, so.damping);
  EXPECT_EQ(c.controller.solver.pinv_tolerance, so.pinv_tolerance);
  EXPECT_EQ(c.controller.solver.singular_threshold, so.singular_threshold);
  EXPECT_EQ(c.controller.solver.transpose_gain, so.transpose_gain);
  const Config defaults;
  EXPECT_EQ(c.task, defaults.task);
  EXPECT_EQ(c.settle_threshold, defaults.settle_threshold);
  EXPECT_EQ(c.log_every, defaults.log_every);
  EXPECT_EQ(c.model.site, defaults.model.site);
}

// The task table's defaults (core/config/task_config.h) fill every key a task does not give;
// the schema's description of `tasks` is written from the same table.
TEST(Config, TaskDefaultsComeFromTheTaskTable) {
  const TaskParams jl = defaultTaskParams(TaskType::JointLimits);
  EXPECT_EQ(jl.margin, 0.1);
  EXPECT_EQ(jl.gain, Eigen::VectorXd::Constant(1, 2.0));
  const TaskParams att = defaultTaskParams(TaskType::VehicleAttitude);
  EXPECT_EQ(att.axes, (std::vector<int>{0, 1}));
  EXPECT_EQ(att.gain, Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(defaultTaskParams(TaskType::Posture).gain, Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_EQ(defaultTaskParams(TaskType::Posture).q.size(), 0);  // the model's q0, filled with the model
  const Config c = load("tasks:\n  - {type: joint_limits, gain: 3}\n  - {type: ee}\n");
  EXPECT_EQ(c.tasks[0].params.margin, 0.1);  // not given: the table's
  EXPECT_EQ(c.tasks[0].params.gain, Eigen::VectorXd::Constant(1, 3.0));
  const std::string& text = taskListDescription();
  EXPECT_NE(text.find("joint_limits {margin: 0.1, gain: 2, activation: smooth}"), std::string::npos) << text;
  EXPECT_NE(text.find("manipulability {gain: 0.2}"), std::string::npos) << text;
}

// Orientation 'follow' needs a path that always moves: refused at the key's line (the Target
// itself only asserts it).
TEST(Config, FollowOnAPathThatStopsIsRefusedAtItsLine) {
  const std::string e = errorOf("target:\n  path: static\n  orientation: follow\n");
  EXPECT_EQ(e.rfind("test.yaml:5:16: key 'target.orientation'", 0), 0u) << e;
  EXPECT_NE(e.find("target.path is 'static'"), std::string::npos) << e;
  EXPECT_EQ(errorOf("target:\n  path: line\n  velocity: [0.1, 0, 0]\n  orientation: follow\n"), "(no error)");
}

TEST(Config, OverridesUseTheSameValidation) {
  const Config c = load("controller:\n  gain: 3\n", {"controller.gain=[1, 2, 3]", "sim.mode=dynamic"});
  EXPECT_EQ(c.controller.gain, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(c.sim.mode, SimMode::Dynamic);
  const std::string e = errorOf("", {"controller.gian=3"});
  EXPECT_NE(e.find("--set controller.gian=3"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'controller.gain'"), std::string::npos) << e;
  EXPECT_NE(errorOf("", {"controller.gain"}).find("expected KEY=VALUE"), std::string::npos);
  // A value that is not YAML still names the key (the fuzzer asserts a key in every exit-2 message).
  EXPECT_EQ(errorOf("", {"target.phase=*nowhere"})
                .rfind("--set target.phase=*nowhere: key 'target.phase': the value is not valid YAML", 0),
            0u);
  EXPECT_EQ(errorOf("sim:\n  mode: kinematic\n", {"sim.mode.x=1"})
                .rfind("--set sim.mode.x=1: key 'sim.mode.x': 'mode' is a value, not a section", 0),
            0u);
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
  EXPECT_NE(e.find("out of range; allowed: >= 1e-06 and <= 0.1 [s]"), std::string::npos) << e;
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
  const Config c = loadConfigString("model:\n  dh:\n    - {type: revolute, a: 1}\n    - {type: prismatic, d: 0.2}\n",
                                    "t.yaml", "/tmp");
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

// A DH joint name goes into the generated MJCF: one that could carry XML markup is refused
// at its line, saying what a name may hold.
TEST(Config, DhJointNameMustBeAnMjcfName) {
  try {
    loadConfigString("model:\n  dh:\n    - {a: 1}\n    - {a: 1, name: 'j1\" range=\"0 0.001\" limited=\"true'}\n",
                     "t.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:4:20: DH row 2: key 'name': joint name 'j1\" range="),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("is not valid; a name is 1 to 100 letters, digits and _ - . : [ ]"),
              std::string::npos)
        << e.what();
  }
  for (const char* bad : {"a b", "x<y", "a&b", "[]{}", "''"}) {
    EXPECT_THROW(
        loadConfigString("model:\n  dh:\n    - {a: 1, name: \"" + std::string(bad) + "\"}\n", "t.yaml", "/tmp"),
        ConfigError)
        << bad;
  }
  EXPECT_EQ(loadConfigString("model:\n  dh:\n    - {a: 1, name: shoulder_pan.1}\n", "t.yaml", "/tmp").model.dh[0].name,
            "shoulder_pan.1");
  EXPECT_TRUE(isMjcfName("wrist:2[a]"));
  EXPECT_FALSE(isMjcfName(""));
  EXPECT_FALSE(isMjcfName(std::string(101, 'a')));
}

// sim.timestep: 1e-300 made lround(duration / dt) overflow to 0 ticks: a run of nothing that
// said ok. A tick count that does not fit the step counter is now bad input naming the keys.
TEST(Config, ATickCountThatOverflowsIsRefusedNamingTheKeys) {
  // The schema's lower bound on sim.timestep (1e-6 s) now refuses it first, with its line.
  const std::string e = errorOf("sim:\n  timestep: 1.0e-300\n");
  EXPECT_NE(
      e.find("test.yaml:4:13: key 'sim.timestep': value 1.0e-300 is out of range; allowed: >= 1e-06 and <= 0.1 [s]"),
      std::string::npos)
      << e;
  EXPECT_NE(errorOf("", {"sim.timestep=1e-300"}).find("--set sim.timestep=1e-300"), std::string::npos);
  // At the limit and below it counts exactly: duration / (timestep x control_every), rounded.
  SimConfig sim;
  EXPECT_EQ(controlTicks(sim), 1000);  // 10 s / (0.002 s x 5)
  sim.duration = 0.0105;
  sim.timestep = 0.001;
  sim.control_every = 2;
  EXPECT_EQ(controlTicks(sim), 5);  // 5.25 ticks -> 5
  sim.duration = 3600;
  sim.timestep = 3600 / kMaxPhysicsSteps;
  sim.control_every = 1;
  EXPECT_LE(std::abs(static_cast<double>(controlTicks(sim)) - kMaxPhysicsSteps), 2.0);
  sim.timestep /= 4;
  EXPECT_THROW(controlTicks(sim), ConfigError);
}

// The audit's messages: a value beyond +-1e300 printed "allowed:  [m]" (the unbounded range
// prints no bounds); a 2,000,126-byte value was echoed whole on one line.
TEST(Config, MessagesSayWhatIsAllowedAndCutHugeValues) {
  std::string e = errorOf("target:\n  point: [1.0e301, 0, 0]\n");
  EXPECT_NE(e.find("key 'target.point': value 1.0e301 is out of range; allowed: numbers of magnitude <= 1e300 [m]"),
            std::string::npos)
      << e;
  e = errorOf("target:\n  radius: 2.0e300\n");
  EXPECT_NE(e.find("allowed: numbers of magnitude <= 1e300 [m]"), std::string::npos) << e;
  const std::string huge(2000000, 'x');
  for (const std::string& body : {"controller:\n  method: " + huge + "\n", "sim:\n  duration: " + huge + "\n"}) {
    e = errorOf(body);
    EXPECT_LT(e.size(), 600u) << e.substr(0, 600);
    EXPECT_NE(e.find(std::string(60, 'x') + "... (2000000 characters)"), std::string::npos) << e.substr(0, 600);
  }
  e = errorOf("", {"controller." + huge + "=1"});  // an unknown key that long (YAML keys stop at 1024)
  EXPECT_LT(e.size(), 900u) << e.substr(0, 900);
  EXPECT_NE(e.find("unknown key 'controller." + std::string(49, 'x') + "... (2000011 characters)'"), std::string::npos)
      << e.substr(0, 900);
  EXPECT_NE(errorOf("", {"sim.duration=" + huge})
                .find("--set sim.duration=" + std::string(47, 'x') + "... (2000013 characters)"),
            std::string::npos);
  EXPECT_EQ(clipForMessage(std::string(80, 'y')), std::string(80, 'y'));
  EXPECT_EQ(clipForMessage(std::string(81, 'y')), std::string(60, 'y') + "... (81 characters)");
  EXPECT_EQ(clipForMessage("sim.du\ration\f\x7f"), "sim.du\\x0dation\\x0c\\x7f");
}

// A DH table nests one body per row; MuJoCo's XML parser stops at 100 nested elements, which
// used to surface as a raw XML_ELEMENT_DEPTH_EXCEEDED. Now the row count is checked first.
TEST(Config, ADhTableLongerThanTheMjcfNestingLimitIsRefused) {
  std::string rows;
  for (int i = 0; i < kMaxDhRows + 1; ++i) rows += "    - {a: 0.01}\n";
  try {
    loadConfigString("model:\n  dh:\n" + rows, "t.yaml", "/tmp");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:3:5: key 'joints': the DH table has 97 rows; at most 96 are allowed"),
              std::string::npos)
        << e.what();
  }
  rows.resize(rows.size() - std::string("    - {a: 0.01}\n").size());
  EXPECT_EQ(loadConfigString("model:\n  dh:\n" + rows, "t.yaml", "/tmp").model.dh.size(), 96u);
}

TEST(Config, DhRowRangeMakesTheJointLimitedAndBadRangesNameTheLine) {
  const Config c = loadConfigString("model:\n  dh:\n    - {a: 1, range: [-1.5, 2]}\n    - {a: 1}\n", "t.yaml", "/tmp");
  EXPECT_TRUE(c.model.dh[0].limited());
  EXPECT_DOUBLE_EQ(c.model.dh[0].lo, -1.5);
  EXPECT_DOUBLE_EQ(c.model.dh[0].hi, 2.0);
  EXPECT_FALSE(c.model.dh[1].limited());
  for (const char* bad : {"[1, -1]", "[1]", "[a, 2]", "3"}) {
    try {
      loadConfigString(std::string("model:\n  dh:\n    - {a: 1}\n    - {a: 1, range: ") + bad + "}\n", "t.yaml",
                       "/tmp");
      FAIL() << bad;
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("t.yaml:4:", 0), 0u) << m;  // file:line:column of the range
      EXPECT_NE(m.find(": DH row 2: key 'range': '"), std::string::npos) << m;
      EXPECT_NE(m.find("lo, hi"), std::string::npos) << m;
    }
  }
}

TEST(Config, TasksListIsParsedInPriorityOrderWithErrorsNamingLineAndKey) {
  const Config c = load(
      "tasks:\n  - {type: posture, q: [0.1, 0.2], gain: 0.5}\n  - {type: ee}\n  - {type: manipulability}\n"
      "controller:\n  priority: singularity_robust\n  joint_limits: false\n");
  ASSERT_EQ(c.tasks.size(), 3u);
  EXPECT_EQ(c.tasks[0].params.type, TaskType::Posture);
  EXPECT_EQ(c.tasks[0].params.q, Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(c.tasks[1].params.type, TaskType::Ee);
  EXPECT_EQ(c.tasks[2].params.gain, Eigen::VectorXd::Constant(1, 0.2));  // the table's default
  EXPECT_EQ(c.controller.priority, PriorityScheme::SingularityRobust);
  EXPECT_FALSE(c.controller.joint_limits);
  EXPECT_TRUE(load("").tasks.empty());
  EXPECT_TRUE(load("").controller.joint_limits);
  const std::string unknown = errorOf("tasks:\n  - {type: ee}\n  - {type: postur}\n");
  EXPECT_NE(unknown.find("test.yaml:5"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("tasks[1].type"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'posture'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("joint_limits, ee, vehicle_attitude"), std::string::npos) << unknown;
  const std::string key = errorOf("tasks:\n  - {type: ee}\n  - {type: posture, margin: 1}\n");
  EXPECT_NE(key.find("tasks[1].margin"), std::string::npos) << key;
  EXPECT_NE(key.find("its keys are: q, gain"), std::string::npos) << key;
  const std::string vehicle = errorOf("tasks:\n  - {type: ee}\n  - {type: vehicle_heading}\n");
  EXPECT_NE(vehicle.find("test.yaml:5"), std::string::npos) << vehicle;
  EXPECT_NE(vehicle.find("vehicle"), std::string::npos) << vehicle;
  EXPECT_NE(errorOf("tasks:\n  - {type: posture}\n").find("no ee task"), std::string::npos);
  EXPECT_NE(errorOf("tasks:\n  - {type: ee}\n  - {type: posture, gain: 0}\n").find("> 0"), std::string::npos);
  EXPECT_NE(
      errorOf("tasks:\n  - {type: ee}\n  - {type: vehicle_attitude, axes: [roll, tilt]}\n").find("roll, pitch, yaw"),
      std::string::npos);
  EXPECT_NE(errorOf("tasks: {type: ee}\n").find("list of tasks"), std::string::npos);
  const std::string list_key = errorOf("tasks:\n  - {type: ee}\n  - {type: posture, [q]: 1}\n");
  EXPECT_NE(list_key.find("test.yaml:5:"), std::string::npos) << list_key;
  EXPECT_NE(list_key.find("key 'tasks[1]': a key must be a name, not '[q]'"), std::string::npos) << list_key;
  EXPECT_NE(errorOf("controller:\n  priority: chiaverini\n").find("recursive, singularity_robust"), std::string::npos);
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
  for (const SchemaEntry& e : configSchema())
    EXPECT_NE(md.find(std::string("`") + e.key + "`"), std::string::npos) << e.key;
}

// Values yaml-cpp would not convert (its raw "bad conversion" used to leak with exit 1): the
// schema's reader decides, so what validation accepts always converts, and what it refuses is
// named with its line, key, value and what is allowed.
TEST(Config, NumbersAreReadAsTheSchemaValidatesThem) {
  EXPECT_EQ(load("output:\n  log_every: 2.0\n").log_every, 2);
  EXPECT_EQ(load("sim:\n  control_every: 1e2\n").sim.control_every, 100);
  std::string e = errorOf("sim:\n  duration: 0x1\n");
  EXPECT_NE(e.find("test.yaml:4:13: key 'sim.duration': '0x1' is not a number [s]"), std::string::npos) << e;
  e = errorOf("output:\n  log_every: 2.5\n");
  EXPECT_NE(e.find("test.yaml:4:14: key 'output.log_every': '2.5' is not a whole number [ticks]"), std::string::npos)
      << e;
  e = errorOf("target:\n  path: waypoints\n  waypoints: [{t: 0x10, p: [0, 0, 0]}]\n");
  EXPECT_NE(e.find("key 'target.waypoints': waypoint time '0x10' is not a number [s]"), std::string::npos) << e;
  e = errorOf("sim:\n  timestep: .inf\n");
  EXPECT_NE(e.find("key 'sim.timestep': '.inf' is not a number [s]"), std::string::npos) << e;
}

TEST(Config, TheTimestepHasALowerBoundMujocoCanUse) {
  EXPECT_DOUBLE_EQ(load("sim:\n  timestep: 1.0e-6\n").sim.timestep, 1e-6);
  const std::string e = errorOf("sim:\n  timestep: 1.0e-7\n");
  EXPECT_NE(
      e.find("test.yaml:4:13: key 'sim.timestep': value 1.0e-7 is out of range; allowed: >= 1e-06 and <= 0.1 [s]"),
      std::string::npos)
      << e;
}

// A DH d of 1e308 passed `vmsim check` and the run failed (exit 1, MuJoCo's text about the
// generated MJCF); two rows with the same joint name were MuJoCo's "repeated name" at a line
// of the generated MJCF. Now both are the DH row's line.
TEST(Config, DhLengthsBeyond1e6AndRepeatedJointNamesAreRefusedAtTheRow) {
  const std::string big = "model:\n  dh:\n    - {a: 1}\n    - {a: 0.75, d: 1e308}\n";
  try {
    loadConfigString(big, "t.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "t.yaml:4:20: DH row 2: key 'd': '1e308' is out of range; allowed: a number of magnitude <= 1e6 (m or rad)");
  }
  EXPECT_EQ(loadConfigString("model:\n  dh:\n    - {a: 1, d: -1e6}\n", "t.yaml", "/tmp").model.dh[0].d, -1e6);
  EXPECT_THROW(loadConfigString("model:\n  dh:\n    - {a: 1, range: [-1e7, 1]}\n", "t.yaml", "/tmp"), ConfigError);
  const std::string same = "model:\n  dh:\n    - {a: 1, name: shoulder}\n    - {a: 1, name: shoulder}\n";
  try {
    loadConfigString(same, "t.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.yaml:4: DH row 2: key 'name': joint name 'shoulder' is also the name of DH row 1 (line 3); joint "
              "names must be unique");
  }
  // A row without a name is joint<row>.
  try {
    loadConfigString("model:\n  dh:\n    - {a: 1}\n    - {a: 1, name: joint1}\n", "t.yaml", "/tmp");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("(a row without a name is joint<row>)"), std::string::npos) << e.what();
  }
}

// model.offset of 1e200 passed `vmsim check`; the run's first tick was not finite (exit 1).
TEST(Config, ModelOffsetBeyond1e6IsRefused) {
  const std::string e = errorOf("  body: link2\n  offset: [1e200, 0, 0]\n");
  EXPECT_EQ(e,
            "test.yaml:4:12: key 'model.offset': value 1e200 is out of range; allowed: >= -1000000 and <= 1000000 [m]");
  EXPECT_EQ(load("  body: link2\n  offset: [0, 0, 0.1]\n").model.offset[2], 0.1);
}

// model.package_path: directories, relative to the config file; one that does not exist is
// named at its line.
TEST(Config, PackagePathIsResolvedAgainstTheConfigDirectory) {
  const Config c = loadConfigString("model:\n  mjcf: " + kMjcf + "\n  package_path: [., /tmp]\n", "t.yaml",
                                    testing::repoPath("configs"));
  EXPECT_EQ(c.model.package_path, (std::vector<std::string>{testing::repoPath("configs"), "/tmp"}));
  const std::string e = errorOf("  package_path: [nowhere_at_all]\n");
  EXPECT_EQ(e.rfind("test.yaml:3:18: key 'model.package_path': 'nowhere_at_all' is not a directory (", 0), 0u) << e;
  EXPECT_NE(errorOf("  package_path: nowhere\n").find("is not a list of directory paths"), std::string::npos);
}

// `vmsim run robot.xml`: a model where a config belongs said only that a config must be a mapping.
TEST(Config, AModelFileGivenAsAConfigSaysSo) {
  for (const char* text : {"<mujoco model=\"arm\">\n  <worldbody/>\n</mujoco>\n",
                           "<?xml version=\"1.0\"?>\n<!-- an arm -->\n<robot name=\"arm\">\n</robot>\n"}) {
    try {
      loadConfigString(text, "robots/arm.xml", "/tmp");
      FAIL();
    } catch (const ConfigError& e) {
      const std::string w = e.what();
      const bool mjcf = std::string(text).find("<mujoco") != std::string::npos;
      EXPECT_EQ(w,
                std::string("robots/arm.xml:1: key '(top level)': this is a robot model file (") +
                    (mjcf ? "MJCF, <mujoco>" : "URDF, <robot>") +
                    "), not an experiment config; a config is YAML that names the model, e.g. 'model: {" +
                    (mjcf ? "mjcf" : "urdf") +
                    ": arm.xml}' (configs/ has examples); 'vmsim inspect robots/arm.xml' shows what vmsim reads from "
                    "the model alone");
    }
  }
}

TEST(Config, AKeyThatIsNotANameIsAnErrorWithItsLine) {
  const std::string e = errorOf("sim:\n  [a, b]: 1\n");
  EXPECT_NE(e.find("test.yaml:4:3: key 'sim': a key must be a name, not '[a, b]'"), std::string::npos) << e;
}

}  // namespace
}  // namespace vmsim
