#include "core/config/config_schema.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/choices.h"
#include "core/config/config_where.h"
#include "core/config/task_config.h"
#include "core/config/yaml_text.h"

namespace vmsim {
namespace {

using VT = ValueType;
constexpr double kInf = 1e300;

// clang-format off
const std::vector<SchemaEntry> kSchema = {
  // model
  {"model.mjcf", VT::Path, "", "", "MJCF (or URDF) file of the robot (relative to the config file). Exactly one of model.mjcf, model.urdf and model.dh. Models written for newer MuJoCo are rewritten where MuJoCo 2.2.2 has an equivalent (docs/models.md)."},
  {"model.urdf", VT::Path, "", "", "URDF file of the robot (or MJCF: the root element decides); fixed links stay bodies, so a tool link can be model.body."},
  {"model.dh", VT::DhTable, "", "", "DH table: a path to a YAML file with a `joints:` list, or an inline list of {type: revolute|prismatic, d, a, alpha, theta[, name][, range: [lo, hi]]} (m, rad). vmsim builds the MJCF from it; a row's range makes its joint limited."},
  {"model.site", VT::String, "ee", "", "End-effector site name in the MJCF."},
  {"model.body", VT::String, "", "", "Instead of a site: the end-effector body (e.g. a URDF tool link); the end effector is its frame at model.offset."},
  {"model.offset", VT::Vector3, "[0, 0, 0]", "m", "With model.body: the end-effector point in the body frame.", -1e6, 1e6},
  {"model.joints", VT::StringList, "[]", "", "Controlled arm joints, in order; empty = the hinge and slide joints on the path from the world (or vehicle.body) to the end effector's body, in chain order (never a gripper's fingers)."},
  {"model.q0", VT::NumberList, "[]", "rad | m", "Initial arm joint positions (one per controlled joint), applied after the keyframe; empty = the keyframe's, else the MJCF's qpos0."},
  {"model.package_path", VT::PathList, "[]", "", "URDF meshes given as package://PKG/PATH: directories searched, in order, for PKG/PATH (or PATH in a directory itself named PKG), before the URDF's own ancestor directories named PKG; relative to the config file (docs/models.md, section 4)."},
  {"model.keyframe", VT::String, "", "", "Initial state (qpos, qvel, ctrl, the vehicle pose) from this MJCF keyframe; empty = the keyframe named home if the model has one and model.q0 is empty."},
  // sim
  {"sim.mode", VT::Choice, "kinematic", "", "kinematic: commanded velocities integrated exactly (ideal velocity-controlled robot); dynamic: full mj_step physics with a low-level velocity controller.", -kInf, kInf, false, choiceList<SimMode>("|")},
  {"sim.duration", VT::Number, "10", "s", "Simulated time.", 0, 3600, true},
  {"sim.timestep", VT::Number, "0.002", "s", "Physics time step (overrides the MJCF option); below 1e-6 s nothing is gained (docs/reliability.md, Limits).", 1e-6, 0.1},
  {"sim.control_every", VT::Integer, "5", "steps", "Physics steps per control tick: control period = timestep * control_every.", 1, 100000},
  {"sim.divergence_error", VT::Number, "10", "m", "The run fails (exit 1) when the position error exceeds this or the state is not finite.", 0, kInf, true},
  // low-level (dynamic mode)
  {"low_level.drive", VT::Choice, "auto", "", "Dynamic mode: what drives the controlled joints. auto: the model's own actuators when every controlled joint has exactly one position-like, velocity or motor actuator, else the torque loop; actuators: the model's (an error if they do not fit); torque: vmsim's torque loop, the model's actuators on those joints switched off (docs/models.md).", -kInf, kInf, false, choiceList<LowLevelDrive>("|")},
  {"low_level.kv", VT::Number, "80", "1/s", "Dynamic mode: velocity-loop gain; joint torque = qfrc_bias + M(q) (kv (qdot_cmd - qdot) + ki integral).", 0, 1e6, true},
  {"low_level.ki", VT::Number, "400", "1/s^2", "Dynamic mode: integral gain of the velocity loop.", 0, 1e8},
  {"low_level.gravity_compensation", VT::Bool, "true", "", "Dynamic mode: add MuJoCo's bias forces qfrc_bias (gravity, Coriolis) to the torque."},
  {"low_level.torque_limit", VT::Number, "1e9", "N m | N", "Dynamic mode: per-joint effort limit (the torque is clipped).", 0, kInf, true},
  // task
  {"task.space", VT::Choice, "position", "", "Controlled task: position (3-D), pose (6-D: position and orientation), planar (x, y).", -kInf, kInf, false, choiceList<TaskSpace>("|")},
  // target
  {"target.path", VT::Choice, "circle", "", "How the target moves.", -kInf, kInf, false, choiceList<TargetPath>("|")},
  {"target.point", VT::Vector3, "[0.4, 0, 0.4]", "m", "static/line: position at t = 0; circle/figure8: centre (world frame)."},
  {"target.velocity", VT::Vector3, "[0, 0, 0]", "m/s", "line: constant velocity."},
  {"target.radius", VT::Number, "0.1", "m", "circle: radius.", 0, kInf, true},
  {"target.amplitude", VT::NumberList, "[0.1, 0.1]", "m", "figure8: half-widths along the plane's u and v axes (2 numbers).", 0, kInf},
  {"target.normal", VT::Vector3, "[0, 0, 1]", "", "circle/figure8: normal of the plane of motion."},
  {"target.period", VT::Number, "5", "s", "circle/figure8: time per loop.", 0, kInf, true},
  {"target.phase", VT::Number, "0", "rad", "circle/figure8: phase at t = 0."},
  {"target.waypoints", VT::Waypoints, "[]", "s, m", "waypoints: list of {t, p: [x, y, z]}, t increasing; piecewise linear, held after the last."},
  {"target.orientation", VT::Choice, "fixed", "", "pose task: fixed orientation (target.rpy), or follow the path tangent (x along the velocity, z along the plane normal) with target.rpy as an offset.", -kInf, kInf, false, choiceList<OrientationMode>("|")},
  {"target.rpy", VT::Vector3, "[0, 0, 0]", "rad", "Orientation R = Rz(yaw) Ry(pitch) Rx(roll): fixed, or the offset on follow."},
  // controller
  {"controller.method", VT::Choice, "dls", "", "Velocity solver J#: inverse, pinv, transpose, dls (damped least squares), wdls (weighted dls), sdls (selectively damped least squares, Buss & Kim 2005).", -kInf, kInf, false, choiceList<SolverMethod>("|")},
  {"controller.gain", VT::NumberOrList, "2", "1/s", "Feedback gain K: a scalar, or the diagonal (one per task row).", 0, kInf},
  {"controller.feedforward", VT::Bool, "true", "", "Add the target velocity sigma_d_dot (feedforward)."},
  {"controller.open_loop", VT::Bool, "false", "", "Open-loop variant: zeta = J# sigma_d_dot with no feedback (the seeds' drifting scheme)."},
  {"controller.damping", VT::Number, "0.05", "m", "dls/wdls: damping lambda.", 0, kInf},
  {"controller.damping_region", VT::Number, "0", "", "dls/wdls: variable damping (Nakamura & Hanafusa; Chiaverini): lambda^2 = damping^2 (1 - (sigma_min/eps)^2) where sigma_min < eps = damping_region, else 0 (the exact pseudo-inverse); per level in a stack. 0 = fixed damping.", 0, kInf},
  {"controller.sdls_gamma_max", VT::Number, "0.7853981633974483", "rad/s | m/s", "sdls: the largest joint speed of a singular mode's share and of the whole command (Buss & Kim's gamma_max, pi/4).", 0, kInf, true},
  {"controller.pinv_tolerance", VT::Number, "1e-6", "", "pinv: singular values below this are dropped.", 0, kInf},
  {"controller.singular_threshold", VT::Number, "1e-3", "", "sigma_min below this marks a tick degraded; the inverse solver refuses (zeta = 0).", 0, kInf},
  {"controller.transpose_gain", VT::Number, "1", "", "transpose: zeta = alpha J^T x_dot.", 0, kInf, true},
  {"controller.weights", VT::NumberList, "[]", "", "wdls: per-DOF weights w_i > 0 (large = expensive, moves less); empty = all 1.", 0, kInf, true},
  {"controller.priority", VT::Choice, "recursive", "", "How the `tasks` stack is solved (docs/task_priority.md): recursive (each level with controller.method on J_i N_{i-1}, compensating the levels above; Siciliano & Slotine) or singularity_robust (each level solved alone, then projected; Chiaverini 1997: bounded through algorithmic singularities, lower levels not compensated).", -kInf, kInf, false, choiceList<PriorityScheme>("|")},
  {"controller.joint_limits", VT::Bool, "true", "", "The hard joint-range guarantee: with limited controlled joints (MJCF ranges, DH `range`), each control period's command is reduced so that no joint can leave its range during it; and, when `tasks` is absent, the set-based joint_limits task (its default keys) sits above the ee task. false reproduces the behaviour without ranges."},
  {"controller.speed_limit", VT::NumberOrList, "1e9", "rad/s | m/s", "Per-DOF speed limit (scalar or one per DOF); the whole command is scaled to keep its direction.", 0, kInf, true},
  // tasks
  {"tasks", VT::TaskList, "", "", taskListDescription().c_str()},
  // vehicle (q = [eta; q_arm], zeta = [nu; q_arm_dot]; see docs/vehicles.md)
  {"vehicle.type", VT::Choice, "none", "", "The base carrying the arm: none (fixed), floating (a body on a free joint, e.g. an underwater vehicle; nu = body twist [u v w p q r]), wheeled (differential drive on a free joint; nu = (v, omega) of the axle midpoint). nu comes first in zeta.", -kInf, kInf, false, choiceList<VehicleType>("|")},
  {"vehicle.body", VT::String, "vehicle", "", "The vehicle body of the MJCF; it must have a free joint."},
  {"vehicle.lock", VT::Bool, "false", "", "Lock the vehicle: its DOFs are removed from zeta and it is held at its initial pose (kinematic: not integrated; dynamic: its free joint is pinned after every physics step)."},
  {"vehicle.eta0", VT::NumberList, "[]", "m, rad", "Initial vehicle pose eta = [x, y, z, roll, pitch, yaw] (R = Rz(yaw) Ry(pitch) Rx(roll)); empty = the MJCF's."},
  {"vehicle.wheel_joints", VT::StringList, "[]", "", "wheeled: the [left, right] wheel hinge joints, each driven by a <velocity> actuator (ctrl = wheel speed, rad/s); positive speed drives forward. They are never arm joints."},
  {"vehicle.wheel_radius", VT::Number, "0", "m", "wheeled: wheel radius r used by the controller; 0 = from the wheel's collision geom.", 0, kInf},
  {"vehicle.track_width", VT::Number, "0", "m", "wheeled: track width b (distance between the wheels); 0 = from the wheel joint anchors.", 0, kInf},
  {"vehicle.wheel_ki", VT::Number, "10", "1/s", "wheeled, dynamic mode: integral gain of the wheel speed loop around each <velocity> servo: ctrl = omega_des + wheel_ki integral(omega_des - omega) dt (removes the servo's steady-state error); 0 = the servo alone.", 0, 1e6},
  {"vehicle.kv", VT::Number, "10", "1/s", "floating, dynamic mode: gain of the vehicle's body-twist loop; wrench = M_vv (kv e_nu + ki integral e_nu) through the thrusters.", 0, 1e6, true},
  {"vehicle.ki", VT::Number, "25", "1/s^2", "floating, dynamic mode: integral gain of the body-twist loop.", 0, 1e8},
  {"vehicle.dofs", VT::StringList, "[]", "", "floating: the vehicle DOFs the controller commands, from [surge, sway, heave, roll, pitch, yaw] (nu keeps their order: u v w p q r); the others are left to the physics (e.g. a passively stable roll and pitch) and are not in zeta; the Jacobian still uses the measured vehicle pose. Empty = the DOFs the thrusters' allocation matrix B actuates (all six without thrusters; `vmsim inspect` prints them).", -kInf, kInf},
  {"vehicle.thruster_weights", VT::NumberList, "[]", "", "floating, dynamic mode: thrust allocation weights w_j > 0, one per thruster in actuator order (a large weight spares that thruster): u minimises sum w_j u_j^2 among the commands that give the wrench; empty = all 1.", 0, kInf, true},
  {"vehicle.buoyancy.volume", VT::Number, "0", "m^3", "floating: displaced volume V of the vehicle body; its buoyancy rho g V (rho: the MJCF's <option density>) acts at vehicle.buoyancy.center; 0 = neutral (the body's inertia-box volume, as without this key).", 0, 1e3},
  {"vehicle.buoyancy.center", VT::NumberList, "[]", "m", "floating: center of buoyancy [x, y, z] in the vehicle body frame; above the COM it gives the righting moment rho g V (r_B - r_G) x ... of naval architecture (passively stable roll and pitch); empty = the body's COM (no righting moment).", -1e3, 1e3},
  {"vehicle.thruster_time_constant", VT::Number, "0", "s", "floating, dynamic mode: first-order lag T of each thrust behind its allocated command, f += (u - f)(1 - exp(-h/T)) per physics step h; 0 = instantaneous thrust.", 0, 100},
  // environment
  {"environment.current", VT::Vector3, "[0, 0, 0]", "m/s", "Water current [vx, vy, vz] in the world frame: the velocity of the medium in MuJoCo's fluid model (mjOption.wind; drag and viscous forces act on the velocity relative to it). Non-zero (or with a non-zero current_amplitude), it replaces the MJCF's <option wind>; zero leaves it.", -100, 100},
  {"environment.current_amplitude", VT::Vector3, "[0, 0, 0]", "m/s", "Slow variation of the current: c(t) = current + current_amplitude sin(2 pi t / current_period), set before every physics step.", -100, 100},
  {"environment.current_period", VT::Number, "60", "s", "Period of the current's variation.", 0, 1e6, true},
  // metrics
  {"metrics.settle_threshold", VT::Number, "0.01", "m", "Settle time = when the position error last drops below this.", 0, kInf, true},
  // output
  {"output.log_every", VT::Integer, "1", "ticks", "Write every N-th control tick to log.csv.", 1, 1000000},
};
// clang-format on

std::string typeName(VT t) {
  switch (t) {
    case VT::Number: return "a number";
    case VT::Integer: return "a whole number";
    case VT::Bool: return "true or false";
    case VT::String: return "a string";
    case VT::Choice: return "one of";
    case VT::Path: return "a file path";
    case VT::Vector3: return "a list of 3 numbers [x, y, z]";
    case VT::NumberOrList: return "a number or a list of numbers";
    case VT::NumberList: return "a list of numbers";
    case VT::StringList: return "a list of strings";
    case VT::PathList: return "a list of directory paths";
    case VT::Waypoints: return "a list of {t: number, p: [x, y, z]}";
    case VT::DhTable: return "a path or a list of DH rows";
    case VT::TaskList: return "a list of tasks {type: ..., ...}";
  }
  return "?";
}

// A value as a message quotes it: flow-style text, cut when huge (clipForMessage).
std::string messageText(const YAML::Node& n) { return clipForMessage(valueText(n)); }

}  // namespace

bool readNumber(const YAML::Node& n, double* out) {
  if (!n.IsScalar()) return false;
  try {
    const std::string s = n.Scalar();
    if (s.find_first_not_of("0123456789+-.eE \t") != std::string::npos) return false;  // hex, inf, nan, text
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos != s.size() || !std::isfinite(v)) return false;
    *out = v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::string markText(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file + ":1:1";  // a document without a mark (empty, or only comments)
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

class Validator {
 public:
  explicit Validator(const ValueOrigins& o) : origins_(o) {}

  void walk(const YAML::Node& node, const std::string& prefix) {
    if (!node.IsMap()) {
      fail(prefix, node, "expected a mapping of keys" + std::string(prefix.empty() ? "" : " under '" + prefix + "'"));
    }
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        fail(prefix.empty() ? "(top level)" : prefix, kv.first,
             "a key must be a name, not '" + valueText(kv.first) + "'");
      }
      const std::string name = kv.first.Scalar();
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      if (const SchemaEntry* e = findSchemaEntry(key)) {
        checkValue(*e, kv.second);
      } else if (isSection(key)) {
        walk(kv.second, key);
      } else {
        unknown(key, kv.first, prefix);
      }
    }
  }

  void checkRequired(const YAML::Node& root) {
    for (const SchemaEntry& e : kSchema) {
      if (e.required && !lookup(root, e.key)) {
        throw ConfigError(markText(origins_.file, root) + ": key '" + e.key + "': missing required key '" + e.key +
                          "' (" + e.description + ")");
      }
    }
  }

 private:
  static YAML::Node lookup(YAML::Node n, const std::string& key) {
    for (const std::string& part : split(key, '.')) {
      if (!n.IsMap() || !n[part]) return YAML::Node();
      n = n[part];
    }
    return n;
  }

  static bool isSection(const std::string& key) {
    for (const SchemaEntry& e : kSchema) {
      const std::string k = e.key;
      if (k.size() > key.size() && k.compare(0, key.size(), key) == 0 && k[key.size()] == '.') return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& key, const YAML::Node& node, const std::string& what) const {
    throw ConfigError(origins_.describe(key, node) + ": " + what);
  }

  [[noreturn]] void unknown(const std::string& key, const YAML::Node& node, const std::string& prefix) const {
    std::vector<std::string> all, siblings;
    for (const SchemaEntry& e : kSchema) {
      all.push_back(e.key);
      const std::string k = e.key;
      const std::string sec = k.substr(0, k.find('.'));
      if (prefix.empty())
        siblings.push_back(sec);
      else if (k.compare(0, prefix.size() + 1, prefix + ".") == 0)
        siblings.push_back(k.substr(prefix.size() + 1, k.find('.', prefix.size() + 1) - prefix.size() - 1));
    }
    std::sort(siblings.begin(), siblings.end());
    siblings.erase(std::unique(siblings.begin(), siblings.end()), siblings.end());
    const std::string leaf = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
    std::string hint;
    std::string near = nearestWord(leaf, siblings);
    if (!near.empty()) {
      hint = " (did you mean '" + (prefix.empty() ? near : prefix + "." + near) + "'?)";
    } else if (!(near = nearestWord(key, all)).empty()) {
      hint = " (did you mean '" + near + "'?)";
    }
    std::string valid;
    for (const std::string& s : siblings) valid += (valid.empty() ? "" : ", ") + s;
    fail(key, node,
         "unknown key '" + clipForMessage(key) + "'" + hint + "; valid keys" +
             (prefix.empty() ? "" : " under '" + prefix + "'") + " are: " + valid);
  }

  void checkNumber(const SchemaEntry& e, const YAML::Node& n, bool integer) const {
    double v = 0;
    if (!readNumber(n, &v) || (integer && v != std::floor(v))) {
      fail(e.key, n, "'" + messageText(n) + "' is not " + typeName(integer ? VT::Integer : VT::Number) + unitSuffix(e));
    }
    const bool low = e.min_exclusive ? v <= e.min : v < e.min;
    if (std::abs(v) > kInf) {  // beyond the sentinels of an unbounded range, which rangeText() leaves out
      fail(e.key, n,
           "value " + messageText(n) + " is out of range; allowed: numbers of magnitude <= 1e300" + unitSuffix(e));
    }
    if (low || v > e.max) fail(e.key, n, "value " + messageText(n) + " is out of range; allowed: " + rangeText(e));
  }

  static std::string unitSuffix(const SchemaEntry& e) {
    return std::string(e.unit).empty() ? "" : std::string(" [") + e.unit + "]";
  }

  void checkNumberList(const SchemaEntry& e, const YAML::Node& n, int size) const {
    if (!n.IsSequence()) fail(e.key, n, "'" + messageText(n) + "' is not " + typeName(e.type));
    if (size >= 0 && static_cast<int>(n.size()) != size) {
      fail(e.key, n,
           "expected " + std::to_string(size) + " numbers, got " + std::to_string(n.size()) + " in " + messageText(n));
    }
    for (const auto& item : n) checkNumber(e, item, false);
  }

  void checkValue(const SchemaEntry& e, const YAML::Node& n) const {
    switch (e.type) {
      case VT::Number: checkNumber(e, n, false); break;
      case VT::Integer: checkNumber(e, n, true); break;
      case VT::Bool: {
        bool b;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
          fail(e.key, n, "'" + messageText(n) + "' is not true or false");
        break;
      }
      case VT::String:
      case VT::Path:
        if (!n.IsScalar() || n.Scalar().empty()) fail(e.key, n, "'" + messageText(n) + "' is not " + typeName(e.type));
        break;
      case VT::Choice: {
        const std::vector<std::string> choices = split(e.choices, '|');
        const std::string v = n.IsScalar() ? clipForMessage(n.Scalar()) : messageText(n);
        if (!n.IsScalar() || std::find(choices.begin(), choices.end(), v) == choices.end()) {
          std::string list;
          for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
          const std::string near = nearestWord(v, choices);
          fail(e.key, n,
               "'" + v + "' is not valid" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                   "; choices are: " + list);
        }
        break;
      }
      case VT::Vector3: checkNumberList(e, n, 3); break;
      case VT::NumberList: checkNumberList(e, n, -1); break;
      case VT::NumberOrList:
        if (n.IsSequence())
          checkNumberList(e, n, -1);
        else
          checkNumber(e, n, false);
        break;
      case VT::StringList:
        if (!n.IsSequence()) fail(e.key, n, "'" + messageText(n) + "' is not a list of strings");
        for (const auto& item : n)
          if (!item.IsScalar()) fail(e.key, item, "'" + messageText(item) + "' is not a string");
        break;
      case VT::PathList:
        if (!n.IsSequence()) fail(e.key, n, "'" + messageText(n) + "' is not " + typeName(e.type));
        for (const auto& item : n)
          if (!item.IsScalar() || item.Scalar().empty())
            fail(e.key, item, "'" + messageText(item) + "' is not a directory path");
        break;
      case VT::Waypoints: {
        if (!n.IsSequence()) fail(e.key, n, "'" + messageText(n) + "' is not " + typeName(e.type));
        double last_t = -kInf;
        for (const auto& w : n) {
          if (!w.IsMap() || !w["t"] || !w["p"] || w.size() != 2)
            fail(e.key, w, "waypoint '" + messageText(w) + "' is not {t: number, p: [x, y, z]}");
          double t = 0;
          if (!readNumber(w["t"], &t))
            fail(e.key, w["t"], "waypoint time '" + messageText(w["t"]) + "' is not a number [s]");
          if (!(t > last_t))
            fail(
                e.key, w["t"],
                "waypoint times must increase strictly; " + messageText(w["t"]) + " follows " + std::to_string(last_t));
          last_t = t;
          SchemaEntry p = e;
          p.min = -kInf;
          checkNumberList(p, w["p"], 3);
        }
        break;
      }
      case VT::TaskList: break;  // parseTaskList (core/config/task_config.h) checks each task with its line
      case VT::DhTable:
        if (n.IsScalar() && !n.Scalar().empty()) break;  // a path, checked on load
        if (!n.IsSequence() || n.size() == 0)
          fail(e.key, n, "expected a path to a DH table file or a non-empty list of DH rows");
        break;
    }
  }

  static std::string rangeText(const SchemaEntry& e) {
    std::ostringstream s;
    s.precision(12);
    if (e.min > -kInf) s << (e.min_exclusive ? "> " : ">= ") << e.min;
    if (e.min > -kInf && e.max < kInf) s << " and ";
    if (e.max < kInf) s << "<= " << e.max;
    return s.str() + unitSuffix(e);
  }

  const ValueOrigins& origins_;
};

}  // namespace

std::string valueText(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

const std::vector<SchemaEntry>& configSchema() { return kSchema; }

const SchemaEntry* findSchemaEntry(const std::string& key) {
  for (const SchemaEntry& e : kSchema) {
    if (key == e.key) return &e;
  }
  return nullptr;
}

std::string ValueOrigins::describe(const std::string& key, const YAML::Node& node) const {
  // The nearest override that set this key or one of its parents.
  for (std::string k = key;;) {
    auto it = overrides.find(k);
    if (it != overrides.end()) return it->second + ": key '" + clipForMessage(key) + "'";
    const size_t dot = k.rfind('.');
    if (dot == std::string::npos) break;
    k = k.substr(0, dot);
  }
  const YAML::Mark m = node.Mark();
  std::string where = file;
  if (!m.is_null()) where += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  return where + ": key '" + clipForMessage(key) + "'";
}

void validateConfigTree(const YAML::Node& root, const ValueOrigins& origins) {
  if (!root || root.IsNull())
    throw ConfigError(origins.file +
                      ":1: the config is empty; it needs at least the key 'model' (model.mjcf or model.dh)");
  Validator v(origins);
  v.walk(root, "");
  v.checkRequired(root);
}

void applyOverride(YAML::Node root, const std::string& assignment, ValueOrigins* origins) {
  const std::string where = "--set " + clipForMessage(assignment);
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(where + ": expected KEY=VALUE, e.g. --set controller.gain=10");
  }
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& ex) {
    throw ConfigError(where + ": key '" + clipForMessage(key) + "': the value is not valid YAML: " + ex.msg);
  }
  if (std::optional<DuplicateKey> d = findDuplicateKey(value, key)) {
    d->first = d->second = YAML::Mark::null_mark();  // lines of the value text, not of a file
    throw ConfigError(where + ": " + duplicateKeyText(*d));
  }
  std::vector<std::string> parts = split(key, '.');
  for (const auto& p : parts) {
    if (p.empty()) throw ConfigError(where + ": empty component in key '" + clipForMessage(key) + "'");
  }
  // Walk down, creating maps. yaml-cpp nodes are handles: assigning n = n[p] would re-bind,
  // so descend with a fresh handle each level.
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = chain.back()[parts[i]];
    if (child && !child.IsMap()) {
      throw ConfigError(where + ": key '" + clipForMessage(key) + "': '" + clipForMessage(parts[i]) +
                        "' is a value, not a section");
    }
    if (!child) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = chain.back()[parts[i]];
    }
    chain.push_back(child);
  }
  chain.back()[parts.back()] = value;
  origins->overrides[key] = where;
}

std::string schemaMarkdown() {
  std::ostringstream s;
  s << "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
  for (const SchemaEntry& e : kSchema) {
    std::string type = typeName(e.type);
    if (e.type == VT::Choice) {
      type = std::string(e.choices);
      std::replace(type.begin(), type.end(), '|', ' ');
      type = "one of: " + type;
    }
    std::string def = e.default_yaml;
    if (e.required)
      def = "(required)";
    else if (def.empty())
      def = "(none)";
    std::string range;
    if (e.type == VT::Number || e.type == VT::Integer || e.type == VT::NumberOrList || e.type == VT::NumberList) {
      if (e.min > -kInf || e.max < kInf) {
        std::ostringstream r;
        r << " Allowed: ";
        if (e.min > -kInf) r << (e.min_exclusive ? "> " : ">= ") << e.min;
        if (e.min > -kInf && e.max < kInf) r << ", ";
        if (e.max < kInf) r << "<= " << e.max;
        r << ".";
        range = r.str();
      }
    }
    s << "| `" << e.key << "` | " << type << " | `" << def << "` | " << e.unit << " | " << e.description << range
      << " |\n";
  }
  return s.str();
}

std::string clipForMessage(const std::string& text) {
  const std::string clipped =
      text.size() <= 80 ? text : text.substr(0, 60) + "... (" + std::to_string(text.size()) + " characters)";
  std::string out;
  for (const char ch : clipped) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u != 0x7f) {
      out += ch;
      continue;
    }
    static const char* const kHex = "0123456789abcdef";
    out += "\\x";
    out += kHex[u >> 4];
    out += kHex[u & 0xf];
  }
  return out;
}

std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  if (word.size() > 200) return best;  // no key is that long; the edit distance would cost |word| x |key| each
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const size_t d = editDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace vmsim
