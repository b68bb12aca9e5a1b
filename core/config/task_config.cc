#include "core/config/task_config.h"

#include <algorithm>
#include <cmath>

#include "core/io/number_format.h"

namespace vmsim {

const std::vector<TaskTypeInfo>& taskTypeTable() {
  static const std::vector<TaskTypeInfo> table = {
      {TaskType::JointLimits,
       {{"margin", "0.1", "rad | m", "zone width at each range end (capped at half the range)"},
        {"gain", "2", "1/s", "gain out of the zone"},
        {"activation", "smooth", "", "smooth | switch: how rows enter the stack"}},
       "set-based: acts within margin of a range end"},
      {TaskType::Ee, {}, "task.space, target, controller.gain"},
      {TaskType::VehicleAttitude,
       {{"axes", "[roll, pitch]", "", "the angles held, 1 to 3 of roll, pitch, yaw"},
        {"rpy", "[0, 0, 0]", "rad", "the angles' desired values"},
        {"gain", "1", "1/s", "gain"}},
       "floating base"},
      {TaskType::VehicleHeading,
       {{"yaw", "0", "rad", "desired heading"}, {"gain", "1", "1/s", "gain"}},
       "floating or wheeled"},
      {TaskType::Posture,
       {{"q", "", "rad | m", "desired arm positions (default model.q0)"}, {"gain", "0.5", "1/s", "gain"}},
       "arm joints toward q"},
      {TaskType::Manipulability, {{"gain", "0.2", "1/s", "gain"}}, "ascend sqrt(det J J^T) of the ee task"},
      {TaskType::VehicleAltitude,
       {{"min", "", "m", "the lowest height allowed over the nearest geom below the vehicle (required)", true},
        {"margin", "0.2", "m", "the task acts within margin above min"},
        {"gain", "1", "1/s", "gain"},
        {"activation", "smooth", "", "smooth | switch"}},
       "set-based, floating base: keeps the vehicle's height over what is below it >= min"},
      {TaskType::Obstacle,
       {{"geoms", "", "", "the obstacle geoms (required)", true},
        {"min_distance", "", "m", "the smallest distance allowed between a robot geom and an obstacle (required)",
         true},
        {"margin", "0.1", "m", "the task acts within margin above min_distance"},
        {"gain", "2", "1/s", "gain"},
        {"bodies", "", "", "the robot bodies kept clear (default: every body of the arm and the vehicle)"},
        {"activation", "smooth", "", "smooth | switch"}},
       "set-based: keeps the robot's bodies >= min_distance from the obstacle geoms"},
  };
  return table;
}

const TaskTypeInfo& taskTypeInfo(TaskType type) {
  const auto& t = taskTypeTable();
  return *std::find_if(t.begin(), t.end(), [&](const TaskTypeInfo& i) { return i.type == type; });
}

const std::string& taskListDescription() {
  static const std::string text = [] {
    std::string s = "The task stack in priority order, highest first (docs/task_priority.md): a list of {type: " +
                    choiceList<TaskType>("|") + ", ...}.";
    for (const TaskTypeInfo& t : taskTypeTable()) {
      s += std::string(" ") + toString(t.type) + " {";
      for (size_t k = 0; k < t.keys.size(); ++k) {
        const TaskKey& key = t.keys[k];
        s += std::string(k ? ", " : "") + key.name + ": " + (*key.default_yaml ? key.default_yaml : "[...]");
      }
      s += std::string("} (") + t.meaning + ");";
    }
    s.back() = '.';
    return s +
           " Gains: scalar or one per task row [1/s]. Absent = [{type: ee}], with joint_limits above it when a "
           "controlled joint is limited and controller.joint_limits is on.";
  }();
  return text;
}

namespace {

constexpr double kMaxTaskGain = 1e6;    // [1/s]
constexpr double kMaxTaskMargin = 1e6;  // [rad | m]
constexpr double kMaxTaskValue = 1e6;   // [rad | m] a posture q, an attitude or heading angle

std::string join(const std::vector<TaskKey>& keys) {
  std::string s;
  for (const TaskKey& k : keys) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

// One element of the list; every message names tasks[i].key with its line.
class TaskParser {
 public:
  TaskParser(const ValueOrigins& o, size_t index) : origins_(o), key_("tasks[" + std::to_string(index) + "]") {}

  TaskConfig parse(const YAML::Node& n) const {
    if (!n.IsMap())
      fail("", n, quoted(n) + " is not a task {type: ..., ...}; types are: " + choiceList<TaskType>(", "));
    if (!n["type"]) fail("", n, "a task needs a 'type'; types are: " + choiceList<TaskType>(", "));
    TaskConfig c;
    c.params.type = parseType(n["type"]);
    c.where = where("", n);
    checkKeys(n, taskTypeInfo(c.params.type));
    for (const TaskKey& k : taskTypeInfo(c.params.type).keys) {
      if (k.required && !n[k.name]) {
        fail("", n, std::string("a ") + toString(c.params.type) + " task needs '" + k.name + "' (" + k.meaning + ")");
      }
    }
    readKeys(defaultsOf(c.params.type), &c);  // the table's defaults, read as a user's values would be
    c.gain_where.clear();
    c.q_where.clear();
    readKeys(n, &c);
    return c;
  }

  // A task node of `type` with every key of the table at its default.
  static YAML::Node defaultsOf(TaskType type) {
    YAML::Node n(YAML::NodeType::Map);
    for (const TaskKey& k : taskTypeInfo(type).keys) {
      if (*k.default_yaml) n[k.name] = YAML::Load(k.default_yaml);
    }
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& sub, const YAML::Node& n, const std::string& what) const {
    throw ConfigError(where(sub, n) + ": " + what);
  }
  // file:line:column, or the --set that gave the list
  std::string where(const std::string& sub, const YAML::Node& n) const {
    const std::string key = sub.empty() ? key_ : key_ + "." + sub;
    const auto set = origins_.overrides.find("tasks");
    if (set != origins_.overrides.end()) return set->second + ": key '" + key + "'";
    return origins_.describe(key, n);
  }

  TaskType parseType(const YAML::Node& type) const {
    TaskType t = TaskType::Ee;
    if (type.IsScalar() && parseChoice(type.Scalar(), &t)) return t;
    std::vector<std::string> names;
    for (const TaskTypeInfo& i : taskTypeTable()) names.push_back(toString(i.type));
    const std::string v = clipForMessage(type.IsScalar() ? type.Scalar() : valueText(type));
    const std::string near = nearestWord(v, names);
    fail("type", type,
         "unknown task type '" + v + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
             "; types are: " + choiceList<TaskType>(", "));
  }

  void checkKeys(const YAML::Node& n, const TaskTypeInfo& info) const {
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        fail("", kv.first, "a key must be a name, not '" + clipForMessage(valueText(kv.first)) + "'");
      const std::string k = kv.first.Scalar();
      if (k == "type") continue;
      const auto known =
          std::find_if(info.keys.begin(), info.keys.end(), [&](const TaskKey& t) { return k == t.name; });
      if (known != info.keys.end()) continue;
      std::vector<std::string> names;
      for (const TaskKey& t : info.keys) names.push_back(t.name);
      const std::string near = nearestWord(k, names);
      fail(k, kv.first,
           "unknown key '" + clipForMessage(k) + "' for a " + toString(info.type) + " task" +
               (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; its keys are: " +
               (info.keys.empty() ? std::string("none (ee uses task.space, target and controller.gain)")
                                  : join(info.keys)));
    }
  }

  void readKeys(const YAML::Node& n, TaskConfig* c) const {
    TaskParams& p = c->params;
    if (n["gain"]) {
      p.gain = vector(bounded(n["gain"], "gain", "1/s", true, {0, true, kMaxTaskGain}));
      c->gain_where = where("gain", n["gain"]);
    }
    if (n["margin"]) p.margin = bounded(n["margin"], "margin", "rad | m", true, {0, true, kMaxTaskMargin})[0];
    if (n["axes"]) p.axes = axes(n["axes"]);
    if (n["min"]) p.bound = nonNegative(n["min"], "min", "m");
    if (n["min_distance"]) p.bound = nonNegative(n["min_distance"], "min_distance", "m");
    if (n["activation"]) {
      const YAML::Node a = n["activation"];
      if (!a.IsScalar() || !parseChoice(a.Scalar(), &p.activation)) {
        fail("activation", a, quoted(a) + " is not valid; choices are: " + choiceList<ActivationMode>(", "));
      }
    }
    if (n["geoms"]) c->geoms = names(n["geoms"], "geoms");
    if (n["bodies"]) c->bodies = names(n["bodies"], "bodies");
    if (n["rpy"]) {
      const std::vector<double> v = bounded(n["rpy"], "rpy", "rad", false, {-kMaxTaskValue, false, kMaxTaskValue});
      if (v.size() != 3) fail("rpy", n["rpy"], "expected 3 numbers [roll, pitch, yaw] (rad), got " + quoted(n["rpy"]));
      p.rpy = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (n["yaw"]) p.yaw = bounded(n["yaw"], "yaw", "rad", true, {-kMaxTaskValue, false, kMaxTaskValue})[0];
    if (n["q"]) {
      p.q = vector(bounded(n["q"], "q", "rad | m", false, {-kMaxTaskValue, false, kMaxTaskValue}));
      c->q_where = where("q", n["q"]);
    }
  }

  // The allowed range of a task number.
  struct Bounds {
    double lo;
    bool lo_open;  // lo itself not allowed
    double hi;
  };

  // numbers(), each within `b`: "'1e308' is out of range; allowed: >= -1e+06 and <= 1e+06 [rad | m]".
  std::vector<double> bounded(const YAML::Node& n, const std::string& sub, const char* unit, bool scalar_ok,
                              const Bounds& b) const {
    const std::vector<double> v = numbers(n, sub, unit, scalar_ok);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if ((b.lo_open ? v[i] > b.lo : v[i] >= b.lo) && v[i] <= b.hi) continue;
      const YAML::Node& at = n.IsSequence() ? n[i] : n;
      fail(sub, at,
           quoted(at) + " is out of range; allowed: " + (b.lo_open ? "> " : ">= ") + formatNumber(b.lo) +
               " and <= " + formatNumber(b.hi) + " [" + unit + "]");
    }
    return v;
  }

  // A value as a message quotes it: '...', cut when huge.
  static std::string quoted(const YAML::Node& n) { return "'" + clipForMessage(valueText(n)) + "'"; }

  // A distance bound (min, min_distance): >= 0 and bounded like the other task numbers.
  double nonNegative(const YAML::Node& n, const std::string& sub, const char* unit) const {
    return bounded(n, sub, unit, true, {0, false, kMaxTaskValue})[0];
  }

  // A non-empty list of names (geoms, bodies of the model).
  std::vector<std::string> names(const YAML::Node& n, const std::string& sub) const {
    if (!n.IsSequence() || n.size() == 0) fail(sub, n, quoted(n) + " is not a non-empty list of names");
    std::vector<std::string> out;
    for (const auto& item : n) {
      if (!item.IsScalar() || item.Scalar().empty()) fail(sub, item, quoted(item) + " is not a name");
      out.push_back(item.Scalar());
    }
    return out;
  }

  static Eigen::VectorXd vector(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }

  double number(const YAML::Node& n, const std::string& sub, const char* unit) const {
    double v = 0;
    if (!readTaskNumber(n, &v)) fail(sub, n, quoted(n) + " is not a number [" + unit + "]");
    return v;
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& sub, const char* unit, bool scalar_ok) const {
    if (scalar_ok && n.IsScalar()) return {number(n, sub, unit)};
    if (!n.IsSequence() || n.size() == 0) {
      fail(sub, n,
           quoted(n) + " is not " + (scalar_ok ? "a number or " : "") + "a non-empty list of numbers [" + unit + "]");
    }
    std::vector<double> v;
    for (const auto& item : n) v.push_back(number(item, sub, unit));
    return v;
  }

  std::vector<int> axes(const YAML::Node& a) const {
    const std::vector<std::string> valid{"roll", "pitch", "yaw"};
    if (!a.IsSequence() || a.size() == 0 || a.size() > 3)
      fail("axes", a, quoted(a) + " is not a list of 1 to 3 of: roll, pitch, yaw");
    std::vector<int> out;
    for (const auto& item : a) {
      const auto it = item.IsScalar() ? std::find(valid.begin(), valid.end(), item.Scalar()) : valid.end();
      if (it == valid.end()) fail("axes", item, quoted(item) + " is not an axis; axes are: roll, pitch, yaw");
      const int idx = static_cast<int>(it - valid.begin());
      if (std::find(out.begin(), out.end(), idx) != out.end())
        fail("axes", item, "axis " + quoted(item) + " is given twice");
      out.push_back(idx);
    }
    return out;
  }

  // A finite decimal number, nothing after it.
  static bool readTaskNumber(const YAML::Node& n, double* v) {
    if (!n.IsScalar()) return false;
    try {
      size_t pos = 0;
      *v = std::stod(n.Scalar(), &pos);
      return pos == n.Scalar().size() && std::isfinite(*v);
    } catch (const std::exception&) {
      return false;
    }
  }

  const ValueOrigins& origins_;
  std::string key_;
};

}  // namespace

TaskParams defaultTaskParams(TaskType type) {
  YAML::Node n(YAML::NodeType::Map);
  n["type"] = toString(type);
  ValueOrigins origins;
  origins.file = "the task defaults";
  return TaskParser(origins, 0).parse(n).params;
}

std::vector<TaskConfig> parseTaskList(const YAML::Node& tasks, const ValueOrigins& origins) {
  if (!tasks.IsSequence() || tasks.size() == 0) {
    throw ConfigError(origins.describe("tasks", tasks) +
                      ": expected a non-empty list of tasks {type: ..., ...} in priority order; types are: " +
                      choiceList<TaskType>(", "));
  }
  std::vector<TaskConfig> out;
  int ee = 0;
  for (size_t i = 0; i < tasks.size(); ++i) {
    out.push_back(TaskParser(origins, i).parse(tasks[i]));
    if (out.back().params.type == TaskType::Ee && ++ee > 1) {
      throw ConfigError(origins.describe("tasks[" + std::to_string(i) + "].type", tasks[i]["type"]) +
                        ": the ee task is given twice; a stack has one ee task");
    }
  }
  if (ee == 0) {
    throw ConfigError(
        origins.describe("tasks", tasks) +
        ": the stack has no ee task; add {type: ee} at its priority (the end effector is what a run tracks)");
  }
  return out;
}

}  // namespace vmsim
