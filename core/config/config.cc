#include "core/config/config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/config/config_where.h"
#include "core/config/dh_table_file.h"
#include "core/config/yaml_text.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace vmsim {
namespace fs = std::filesystem;

Eigen::Vector3d EnvironmentConfig::currentAt(double t) const {
  if (amplitude.isZero()) return current;
  return current + amplitude * std::sin(2.0 * M_PI * t / period);
}

namespace {

// The node at a dotted key of the tree (with its mark); a null node when absent.
YAML::Node lookupKey(const YAML::Node& root, const std::string& key) {
  YAML::Node n = root;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& cn = n;  // const: a missing key is not inserted
    const YAML::Node child = cn[part];
    if (!child) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(child);
  }
  return n;
}

// Value at a dotted key (the tree's node, with its mark), or the schema default.
YAML::Node valueOf(const YAML::Node& root, const std::string& key) {
  if (const YAML::Node n = lookupKey(root, key)) return n;
  const SchemaEntry* e = findSchemaEntry(key);
  if (!e) throw std::logic_error("config key not in schema: " + key);
  return std::string(e->default_yaml).empty() ? YAML::Node() : YAML::Load(e->default_yaml);
}

// Numbers through the schema's reader (what validation accepted always converts).
double toNumber(const YAML::Node& n) {
  double v = 0;
  if (!readNumber(n, &v)) throw std::logic_error("a validated number does not convert: " + n.Scalar());
  return v;
}
double num(const YAML::Node& r, const std::string& k) { return toNumber(valueOf(r, k)); }
int whole(const YAML::Node& r, const std::string& k) { return static_cast<int>(toNumber(valueOf(r, k))); }
bool flag(const YAML::Node& r, const std::string& k) { return valueOf(r, k).as<bool>(); }
std::string text(const YAML::Node& r, const std::string& k) {
  YAML::Node n = valueOf(r, k);
  return n && !n.IsNull() ? n.as<std::string>() : std::string();  // no default: ""
}
std::vector<double> numbers(const YAML::Node& r, const std::string& k) {
  YAML::Node n = valueOf(r, k);
  if (!n) return {};
  if (n.IsScalar()) return {toNumber(n)};
  std::vector<double> out;
  for (const auto& item : n) out.push_back(toNumber(item));
  return out;
}
Eigen::Vector3d vec3(const YAML::Node& r, const std::string& k) {
  const std::vector<double> v = numbers(r, k);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::string resolvePath(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

double dhNumber(const YAML::Node& row, const char* key, const std::string& where, size_t i) {
  if (!row[key]) return 0.0;
  double v = 0;
  const bool number = readNumber(row[key], &v);
  if (!number || std::abs(v) > kMaxDhMagnitude) {
    throw ConfigError(markText(where, row[key]) + ": DH row " + std::to_string(i + 1) + ": key '" + key + "': '" +
                      (row[key].IsScalar() ? clipForMessage(row[key].Scalar()) : std::string("(a list or mapping)")) +
                      (number ? "' is out of range; allowed: a number of magnitude <= 1e6 (m or rad)"
                              : "' is not a finite number (m or rad)"));
  }
  return v;
}

// A model file (MJCF, DH table) must be a regular input file: a device or a directory would
// hang or fail inside MuJoCo / yaml-cpp. `where` ends in "file '".
void checkModelFile(const std::string& where, const std::string& path) {
  const std::string why = inputFileProblem(path);
  if (why == "does not exist") throw ConfigError(where + path + "' does not exist");
  if (!why.empty()) throw ConfigError(where + path + "' " + why + "; " + kInputFileRule);
}

// `range: [lo, hi]` of a DH row (rad for revolute, m for prismatic joints), lo < hi.
void parseDhRange(const YAML::Node& n, const std::string& where, size_t i, DhRow* row) {
  const std::string at = markText(where, n) + ": DH row " + std::to_string(i + 1) + ": key 'range'";
  std::vector<double> v;
  double x = 0;
  if (n.IsSequence()) {
    for (const auto& item : n) {
      if (!readNumber(item, &x)) break;
      v.push_back(x);
    }
  }
  if (!n.IsSequence() || v.size() != n.size() || v.size() != 2 || !(v[0] < v[1]) || std::abs(v[0]) > kMaxDhMagnitude ||
      std::abs(v[1]) > kMaxDhMagnitude) {
    throw ConfigError(at + ": '" + clipForMessage(valueText(n)) +
                      "' is not 2 finite numbers [lo, hi] with lo < hi, of magnitude <= 1e6 (rad, or m for a "
                      "prismatic joint)");
  }
  row->lo = v[0];
  row->hi = v[1];
}

// The generated MJCF names row i's joint `name` or "joint<i>": two rows must not share one.
void checkDhNamesUnique(const std::vector<DhRow>& rows, const std::vector<int>& lines, const std::string& where) {
  std::map<std::string, size_t> seen;  // joint name -> row index
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string name = rows[i].name.empty() ? "joint" + std::to_string(i + 1) : rows[i].name;
    const auto [it, fresh] = seen.emplace(name, i);
    if (fresh) continue;
    throw ConfigError(
        where + ":" + std::to_string(lines[i]) + ": DH row " + std::to_string(i + 1) + ": key 'name': joint name '" +
        clipForMessage(name) + "' is also the name of DH row " + std::to_string(it->second + 1) + " (line " +
        std::to_string(lines[it->second]) + ")" +
        (rows[i].name.empty() || rows[it->second].name.empty() ? " (a row without a name is joint<row>)" : "") +
        "; joint names must be unique");
  }
}

// A vehicle task needs a vehicle that moves: attitude a floating one, heading either kind.
void checkTasksFitVehicle(const Config& c, const std::vector<TaskConfig>& tasks) {
  for (const TaskConfig& t : tasks) {
    const bool attitude = t.params.type == TaskType::VehicleAttitude || t.params.type == TaskType::VehicleAltitude,
               heading = t.params.type == TaskType::VehicleHeading;
    if (!attitude && !heading) continue;
    const std::string have =
        std::string("vehicle.type is '") + toString(c.vehicle.type) + "'" + (c.vehicle.lock ? " and locked" : "");
    if (attitude && (c.vehicle.type != VehicleType::Floating || c.vehicle.lock)) {
      throw ConfigError(t.where + ": a " + toString(t.params.type) +
                        " task needs a floating vehicle that moves (vehicle.type floating, vehicle.lock false); " +
                        have);
    }
    if (heading && (c.vehicle.type == VehicleType::None || c.vehicle.lock)) {
      throw ConfigError(t.where +
                        ": a vehicle_heading task needs a vehicle that moves (vehicle.type floating or wheeled, "
                        "vehicle.lock false); " +
                        have);
    }
  }
}

// model: exactly one of model.mjcf, model.urdf, model.dh (the DH table read here), the end effector, joints, q0.
void buildModel(const YAML::Node& root, const ValueOrigins& origins, Config* out) {
  Config& c = *out;
  const bool has_mjcf = root["model"] && root["model"]["mjcf"];
  const bool has_urdf = root["model"] && root["model"]["urdf"];
  const bool has_dh = root["model"] && root["model"]["dh"];
  const int models = int(has_mjcf) + int(has_urdf) + int(has_dh);
  if (models != 1) {
    const YAML::Node at = root["model"] ? (has_dh ? root["model"]["dh"] : root["model"]) : root;
    throw ConfigError(markText(origins.file, at) +
                      ": key 'model': give exactly one of 'model.mjcf' (an MJCF file), 'model.urdf' (a URDF file) or "
                      "'model.dh' (a DH table)" +
                      (models > 1      ? std::string("; more than one is given")
                       : root["model"] ? "; none is given"
                                       : "; the config has no 'model' section"));
  }
  if (has_mjcf || has_urdf) {
    c.model.file_key = has_mjcf ? "model.mjcf" : "model.urdf";
    c.model.mjcf_path = resolvePath(c.base_dir, text(root, c.model.file_key));
    checkModelFile(origins.describe(c.model.file_key, root["model"][has_mjcf ? "mjcf" : "urdf"]) + ": file '",
                   c.model.mjcf_path);
  } else {
    YAML::Node dh = root["model"]["dh"];
    if (dh.IsScalar()) {
      const std::string path = resolvePath(c.base_dir, dh.Scalar());
      checkModelFile(origins.describe("model.dh", dh) + ": DH table file '", path);
      const DhTableFile table = loadDhTableFile(path, origins.describe("model.dh", dh));
      c.model.dh_convention = table.convention;
      c.model.dh = table.rows;
      c.model.dh_source = path;
    } else {
      c.model.dh = parseDhRows(dh, origins.file);  // inline rows: their marks are in the config file
      c.model.dh_source = origins.file;
    }
  }
  c.model.site = text(root, "model.site");
  c.model.site_given = root["model"] && root["model"]["site"];
  c.model.body = text(root, "model.body");
  c.model.offset = numbers(root, "model.offset");
  c.model.keyframe = text(root, "model.keyframe");
  c.model.joints = valueOf(root, "model.joints").as<std::vector<std::string>>();
  c.model.q0 = numbers(root, "model.q0");
  const YAML::Node given = root["model"]["package_path"];
  for (const YAML::Node& d : given ? given : YAML::Node(YAML::NodeType::Sequence)) {
    std::string dir = resolvePath(c.base_dir, d.Scalar());
    if (dir.size() > 1 && dir.back() == '/') dir.pop_back();  // "configs/." is "configs/"
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw ConfigError(origins.describe("model.package_path", d) + ": '" + clipForMessage(d.Scalar()) +
                        "' is not a directory (" + dir + "); allowed: directories that hold ROS packages");
    }
    c.model.package_path.push_back(dir);
  }
}

// sim and low_level.
void buildSim(const YAML::Node& root, const ValueOrigins& origins, Config* out) {
  Config& c = *out;
  parseChoice(text(root, "sim.mode"), &c.sim.mode);
  c.sim.duration = num(root, "sim.duration");
  c.sim.timestep = num(root, "sim.timestep");
  c.sim.control_every = whole(root, "sim.control_every");
  c.sim.divergence_error = num(root, "sim.divergence_error");
  try {
    (void)controlTicks(c.sim);
  } catch (const ConfigError& e) {
    const YAML::Node& tree = root;  // const: looking up does not add keys
    const bool given = tree["sim"] && tree["sim"]["timestep"];
    throw ConfigError((given ? origins.describe("sim.timestep", tree["sim"]["timestep"]) : origins.file) + ": " +
                      e.what());
  }
  parseChoice(text(root, "low_level.drive"), &c.low_level.drive);
  c.low_level.kv = num(root, "low_level.kv");
  c.low_level.ki = num(root, "low_level.ki");
  c.low_level.gravity_compensation = flag(root, "low_level.gravity_compensation");
  c.low_level.torque_limit = num(root, "low_level.torque_limit");
}

// vehicle.dofs: names from surge, sway, heave, roll, pitch, yaw, each once, floating only.
void checkVehicleDofs(const Config& c) {
  const std::vector<std::string>& dofs = c.vehicle.dofs;
  if (dofs.empty()) return;
  const std::string allowed = "surge, sway, heave, roll, pitch, yaw";
  if (c.vehicle.type != VehicleType::Floating) {
    throw ConfigError(c.describeKey("vehicle.dofs") +
                      ": vehicle.dofs is only used with vehicle.type 'floating' (the type is '" +
                      toString(c.vehicle.type) + "')");
  }
  for (size_t i = 0; i < dofs.size(); ++i) {
    const bool known = (", " + allowed + ",").find(", " + dofs[i] + ",") != std::string::npos;
    const bool repeated =
        std::find(dofs.begin(), dofs.begin() + static_cast<long>(i), dofs[i]) != dofs.begin() + static_cast<long>(i);
    if (!known || repeated) {
      throw ConfigError(c.describeKey("vehicle.dofs") + ": '" + clipForMessage(dofs[i]) + "' " +
                        (known ? "is given twice" : "is not a vehicle DOF") + "; allowed: " + allowed +
                        " (each at most once)");
    }
  }
}

// vehicle.
void buildVehicle(const YAML::Node& root, const ValueOrigins&, Config* out) {
  Config& c = *out;
  VehicleConfig& veh = c.vehicle;
  parseChoice(text(root, "vehicle.type"), &veh.type);
  veh.body = text(root, "vehicle.body");
  veh.lock = flag(root, "vehicle.lock");
  veh.eta0 = numbers(root, "vehicle.eta0");
  if (!veh.eta0.empty() && veh.eta0.size() != 6) {
    throw ConfigError(c.describeKey("vehicle.eta0") +
                      ": expected 6 numbers [x, y, z, roll, pitch, yaw] (m, rad), got " +
                      std::to_string(veh.eta0.size()));
  }
  veh.wheel_joints = valueOf(root, "vehicle.wheel_joints").as<std::vector<std::string>>();
  if (veh.type == VehicleType::Wheeled && veh.wheel_joints.size() != 2) {
    throw ConfigError(describeKeyOr(c, "vehicle.wheel_joints", "vehicle.type") +
                      ": vehicle.type 'wheeled' needs exactly 2 wheel joints [left, right], got " +
                      std::to_string(veh.wheel_joints.size()));
  }
  if (veh.type != VehicleType::Wheeled && !veh.wheel_joints.empty()) {
    throw ConfigError(c.describeKey("vehicle.wheel_joints") +
                      ": wheel joints are only used with vehicle.type 'wheeled' (the type is '" + toString(veh.type) +
                      "')");
  }
  veh.wheel_radius = num(root, "vehicle.wheel_radius");
  veh.track_width = num(root, "vehicle.track_width");
  veh.wheel_ki = num(root, "vehicle.wheel_ki");
  veh.kv = num(root, "vehicle.kv");
  veh.ki = num(root, "vehicle.ki");
  veh.thruster_weights = numbers(root, "vehicle.thruster_weights");
  veh.dofs = valueOf(root, "vehicle.dofs").as<std::vector<std::string>>();
  checkVehicleDofs(c);
  veh.thruster_time_constant = num(root, "vehicle.thruster_time_constant");
  veh.buoyancy_volume = num(root, "vehicle.buoyancy.volume");
  veh.buoyancy_center = numbers(root, "vehicle.buoyancy.center");
  if (!veh.buoyancy_center.empty() && veh.buoyancy_center.size() != 3) {
    throw ConfigError(c.describeKey("vehicle.buoyancy.center") +
                      ": expected 3 numbers [x, y, z] (m, vehicle body frame), got " +
                      std::to_string(veh.buoyancy_center.size()));
  }
  if (veh.hydrostatics() && veh.type != VehicleType::Floating) {
    throw ConfigError(describeKeyOr(c, "vehicle.buoyancy.volume", "vehicle.buoyancy.center") +
                      ": vehicle.buoyancy is only used with vehicle.type 'floating' (the type is '" +
                      toString(veh.type) + "')");
  }
}

// environment: the water current.
void buildEnvironment(const YAML::Node& root, const ValueOrigins&, Config* out) {
  EnvironmentConfig& e = out->environment;
  e.current = vec3(root, "environment.current");
  e.amplitude = vec3(root, "environment.current_amplitude");
  e.period = num(root, "environment.current_period");
  e.given = !e.current.isZero() || !e.amplitude.isZero();  // zero: the MJCF's <option wind> stays
}

// task.space and target (the rules Target asserts, checked here with the key's line).
void buildTarget(const YAML::Node& root, const ValueOrigins&, Config* out) {
  Config& c = *out;
  parseChoice(text(root, "task.space"), &c.task);
  TargetSpec& t = c.target;
  parseChoice(text(root, "target.path"), &t.path);
  t.point = vec3(root, "target.point");
  t.velocity = vec3(root, "target.velocity");
  t.radius = num(root, "target.radius");
  const std::vector<double> amp = numbers(root, "target.amplitude");
  if (amp.size() != 2) {
    throw ConfigError(c.describeKey("target.amplitude") + ": expected 2 numbers [along u, along v] in m, got " +
                      std::to_string(amp.size()));
  }
  t.amplitude = Eigen::Vector2d(amp[0], amp[1]);
  t.normal = vec3(root, "target.normal");
  if (t.normal.norm() < 1e-12) {
    throw ConfigError(c.describeKey("target.normal") + ": the normal must be non-zero");
  }
  t.period = num(root, "target.period");
  t.phase = num(root, "target.phase");
  for (const auto& w : valueOf(root, "target.waypoints")) {
    std::vector<double> p;
    for (const auto& x : w["p"]) p.push_back(toNumber(x));
    t.waypoints.push_back({toNumber(w["t"]), Eigen::Vector3d(p[0], p[1], p[2])});
  }
  if (t.path == TargetPath::Waypoints && t.waypoints.empty()) {
    throw ConfigError(c.describeKey("target.path") +
                      ": path 'waypoints' needs at least one waypoint {t, p} in target.waypoints");
  }
  parseChoice(text(root, "target.orientation"), &t.orientation);
  t.rpy = vec3(root, "target.rpy");
  if (t.orientation == OrientationMode::Follow && !alwaysMoves(t)) {
    throw ConfigError(c.describeKey("target.orientation") +
                      ": orientation 'follow' needs a path that always moves "
                      "(line with non-zero velocity, circle or figure8); target.path is '" +
                      toString(t.path) + "'");
  }
}

// controller.
void buildController(const YAML::Node& root, const ValueOrigins&, Config* out) {
  Config& c = *out;
  ControllerConfig& k = c.controller;
  parseChoice(text(root, "controller.method"), &k.method);
  k.gain = numbers(root, "controller.gain");
  const int m = taskDimension(c.task);
  if (k.gain.size() != 1 && static_cast<int>(k.gain.size()) != m) {
    throw ConfigError(c.describeKey("controller.gain") + ": " + std::to_string(k.gain.size()) + " gains given; task '" +
                      toString(c.task) + "' needs a scalar or " + std::to_string(m));
  }
  k.feedforward = flag(root, "controller.feedforward");
  k.open_loop = flag(root, "controller.open_loop");
  k.solver.damping = num(root, "controller.damping");
  k.solver.damping_region = num(root, "controller.damping_region");
  k.solver.sdls_gamma_max = num(root, "controller.sdls_gamma_max");
  k.solver.pinv_tolerance = num(root, "controller.pinv_tolerance");
  k.solver.singular_threshold = num(root, "controller.singular_threshold");
  k.solver.transpose_gain = num(root, "controller.transpose_gain");
  const std::vector<double> w = numbers(root, "controller.weights");
  k.solver.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  k.speed_limit = numbers(root, "controller.speed_limit");
  parseChoice(text(root, "controller.priority"), &k.priority);
  k.joint_limits = flag(root, "controller.joint_limits");
}

// tasks: the stack as given, checked against the vehicle and the method.
void buildTasks(const YAML::Node& root, const ValueOrigins& origins, Config* out) {
  Config& c = *out;
  if (root["tasks"]) {
    c.tasks = parseTaskList(root["tasks"], origins);
    checkTasksFitVehicle(c, c.tasks);
    if (c.tasks.size() > 1 && c.controller.method == SolverMethod::Inverse) {
      throw ConfigError(c.describeKey("controller.method") +
                        ": 'inverse' solves square Jacobians only, and the levels below the first of a task stack are "
                        "projected (not square); use pinv, dls, wdls or transpose with `tasks`");
    }
  }
}

Config build(YAML::Node root, const ValueOrigins& origins, const std::string& base_dir) {
  validateConfigTree(root, origins);
  Config c;
  c.source = origins.file;
  c.base_dir = base_dir;
  c.tree = root;
  c.origins = origins;
  for (auto part : {buildModel, buildSim, buildVehicle, buildEnvironment, buildTarget, buildController, buildTasks})
    part(root, origins, &c);
  c.settle_threshold = num(root, "metrics.settle_threshold");
  c.log_every = whole(root, "output.log_every");
  return c;
}

// A robot model given where a config belongs (`vmsim run robot.xml`): an XML document whose
// root is <mujoco> or <robot> reads as one YAML string, and the message said only that the
// config must be a mapping.
void refuseModelFile(const std::string& text, const std::string& source_name) {
  size_t at = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a UTF-8 byte order mark
  at = text.find_first_not_of(" \t\r\n", at);
  if (at == std::string::npos || text[at] != '<') return;
  const size_t head = std::min(text.size(), at + 4096);  // the root comes after a declaration or a comment
  const bool mjcf = text.find("<mujoco", at) < head, urdf = text.find("<robot", at) < head;
  if (!mjcf && !urdf) return;
  throw ConfigError(source_name + ":1: key '(top level)': this is a robot model file (" +
                    (mjcf ? "MJCF, <mujoco>" : "URDF, <robot>") +
                    "), not an experiment config; a config is YAML that names the model, e.g. 'model: {" +
                    (mjcf ? "mjcf" : "urdf") + ": " + clipForMessage(fs::path(source_name).filename().string()) +
                    "}' (configs/ has examples); 'vmsim inspect " + clipForMessage(source_name) +
                    "' shows what vmsim reads from the model alone");
}

}  // namespace

bool Config::gives(const std::string& key) const { return static_cast<bool>(lookupKey(tree, key)); }

std::string Config::describeKey(const std::string& key) const {
  const YAML::Node n = lookupKey(tree, key);
  if (n) return origins.describe(key, n);
  // A default: name the line of the nearest section the file gives that would hold the key
  // (the document's start for a key whose whole section is absent).
  for (std::string section = key; !section.empty();) {
    const size_t dot = section.rfind('.');
    section = dot == std::string::npos ? std::string() : section.substr(0, dot);
    const YAML::Node s = section.empty() ? tree : lookupKey(tree, section);
    if (!s || s.Mark().is_null()) continue;
    const std::string where =
        origins.file + ":" + std::to_string(s.Mark().line + 1) + ":" + std::to_string(s.Mark().column + 1) + ": ";
    const std::string in = section.empty() ? "" : "in section '" + section + "': ";
    return where + in + "key '" + key + "' (default)";
  }
  return origins.file + ": key '" + key + "' (default)";
}

std::string describeKeyOr(const Config& c, const std::string& key, const std::string& instead) {
  if (c.gives(key) || !c.gives(instead)) return c.describeKey(key);
  return c.describeKey(instead) + " (with the default " + key + ": " + c.valueText(key) + ")";
}

std::string Config::valueText(const std::string& key) const {
  const YAML::Node n = lookupKey(tree, key);
  if (!n) {
    const SchemaEntry* e = findSchemaEntry(key);
    return e ? e->default_yaml : "";
  }
  return n.IsScalar() ? n.Scalar() : vmsim::valueText(n);
}

DhConvention parseDhConvention(const YAML::Node& table_file, const std::string& where) {
  const YAML::Node n = table_file["convention"];
  if (!n) return DhConvention::Standard;
  const std::string v = n.IsScalar() ? n.Scalar() : "";
  if (v == "standard") return DhConvention::Standard;
  if (v == "modified") return DhConvention::Modified;
  throw ConfigError(
      markText(where, n) + ": key 'convention': '" + v +
      "' is not valid; choices are: standard (the seeds' DH), modified (Craig's, e.g. Franka's Panda table)");
}

std::vector<DhRow> parseDhRows(const YAML::Node& rows, const std::string& where) {
  if (!rows.IsSequence() || rows.size() == 0) {
    throw ConfigError(markText(where, rows) +
                      ": key 'joints': a DH table must be a non-empty list of rows {type, d, a, alpha, theta, name}");
  }
  if (rows.size() > static_cast<size_t>(kMaxDhRows)) {
    throw ConfigError(markText(where, rows) + ": key 'joints': the DH table has " + std::to_string(rows.size()) +
                      " rows; at most " + std::to_string(kMaxDhRows) +
                      " are allowed (the MJCF nests one body per row, and "
                      "MuJoCo's XML parser refuses elements nested 100 deep)");
  }
  std::vector<DhRow> out;
  std::vector<int> lines;  // each row's line
  for (size_t i = 0; i < rows.size(); ++i) {
    const YAML::Node& r = rows[i];
    const std::string at = where + ":" + std::to_string(r.Mark().line + 1);
    if (!r.IsMap())
      throw ConfigError(at + ": DH row " + std::to_string(i + 1) +
                        ": key 'joints': a row must be a mapping {type, d, a, alpha, theta}");
    for (const auto& kv : r) {
      if (!kv.first.IsScalar())
        throw ConfigError(at + ": DH row " + std::to_string(i + 1) + ": key '?': a key must be a name");
      const std::string key = kv.first.Scalar();
      if (key != "type" && key != "d" && key != "a" && key != "alpha" && key != "theta" && key != "name" &&
          key != "range") {
        const std::string near = nearestWord(key, {"type", "d", "a", "alpha", "theta", "name", "range"});
        throw ConfigError(at + ": DH row " + std::to_string(i + 1) + ": unknown key '" + clipForMessage(key) + "'" +
                          (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                          "; valid keys are: type, d, a, alpha, theta, name, range");
      }
    }
    DhRow row;
    if (r["type"] && !r["type"].IsScalar())
      throw ConfigError(markText(where, r["type"]) + ": DH row " + std::to_string(i + 1) +
                        ": key 'type': expected revolute or prismatic");
    if (r["name"] && !r["name"].IsScalar())
      throw ConfigError(markText(where, r["name"]) + ": DH row " + std::to_string(i + 1) +
                        ": key 'name': expected a joint name");
    const std::string type = r["type"] ? r["type"].Scalar() : "revolute";
    if (type == "revolute")
      row.type = JointType::Revolute;
    else if (type == "prismatic")
      row.type = JointType::Prismatic;
    else
      throw ConfigError(at + ": DH row " + std::to_string(i + 1) + ": key 'type': '" + clipForMessage(type) +
                        "' is not valid; choices are: revolute, prismatic");
    row.d = dhNumber(r, "d", where, i);
    row.a = dhNumber(r, "a", where, i);
    row.alpha = dhNumber(r, "alpha", where, i);
    row.theta = dhNumber(r, "theta", where, i);
    if (r["name"]) {
      row.name = r["name"].IsScalar() ? r["name"].Scalar() : std::string();
      if (!isMjcfName(row.name)) {  // it goes into the generated MJCF: never markup
        throw ConfigError(markText(where, r["name"]) + ": DH row " + std::to_string(i + 1) +
                          ": key 'name': joint name '" + clipForMessage(row.name) + "' is not valid; " + kMjcfNameRule);
      }
    }
    if (r["range"]) parseDhRange(r["range"], where, i, &row);
    out.push_back(row);
    lines.push_back(r.Mark().line + 1);
  }
  checkDhNamesUnique(out, lines, where);
  return out;
}

long controlTicks(const SimConfig& sim) {
  const double dt_control = sim.timestep * sim.control_every;
  const double ticks = std::round(sim.duration / dt_control);
  const double steps = ticks * sim.control_every;
  if (!(dt_control > 0) || !std::isfinite(ticks) || !(steps <= kMaxPhysicsSteps)) {
    std::ostringstream s;
    s.precision(6);
    s << "keys 'sim.duration', 'sim.timestep', 'sim.control_every': " << sim.duration << " s at a timestep of "
      << sim.timestep << " s x " << sim.control_every << " is " << steps
      << " physics steps; a run counts at most 2^53 = " << static_cast<long long>(kMaxPhysicsSteps)
      << " (raise sim.timestep or shorten sim.duration)";
    throw ConfigError(s.str());
  }
  return static_cast<long>(ticks);
}

Config loadConfigString(const std::string& text_in, const std::string& source_name, const std::string& base_dir,
                        const std::vector<std::string>& overrides) {
  ValueOrigins origins;
  origins.file = source_name;
  refuseModelFile(text_in, source_name);
  YAML::Node root = parseYamlText(text_in, source_name);  // a key given twice is an error here
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw ConfigError(
        markText(source_name, root) +
        ": key '(top level)': the config must be a mapping of sections (model, sim, task, target, controller, ...)");
  }
  for (const std::string& o : overrides) applyOverride(root, o, &origins);
  Config c = build(root, origins, base_dir);
  c.overrides = overrides;
  return c;
}

Config loadConfigFile(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = readInputFile(path, "config file");
  const std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  return loadConfigString(text, path, dir, overrides);
}

std::string defaultConfigPath() {
#ifdef VMSIM_DEFAULT_CONFIG
  return VMSIM_DEFAULT_CONFIG;
#else
  return "configs/default.yaml";
#endif
}

}  // namespace vmsim
