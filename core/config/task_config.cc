#include "core/config/task_config.h"

#include <algorithm>
#include <cmath>

namespace vmsim {

namespace {

struct TypeInfo {
  TaskType type;
  std::vector<std::string> keys;  // besides `type`
};

const std::vector<TypeInfo>& typeTable() {
  static const std::vector<TypeInfo> table = {
      {TaskType::JointLimits, {"margin", "gain"}},
      {TaskType::Ee, {}},
      {TaskType::VehicleAttitude, {"axes", "rpy", "gain"}},
      {TaskType::VehicleHeading, {"yaw", "gain"}},
      {TaskType::Posture, {"q", "gain"}},
      {TaskType::Manipulability, {"gain"}},
  };
  return table;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}


class TaskParser {
 public:
  TaskParser(const ValueOrigins& o, size_t index) : origins_(o), key_("tasks[" + std::to_string(index) + "]") {}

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

  double number(const YAML::Node& n, const std::string& sub, const char* unit) const {
    double v = 0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        size_t pos = 0;
        v = std::stod(n.Scalar(), &pos);
        ok = pos == n.Scalar().size() && std::isfinite(v);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok) fail(sub, n, "'" + valueText(n) + "' is not a number [" + unit + "]");
    return v;
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& sub, const char* unit, bool scalar_ok) const {
    if (scalar_ok && n.IsScalar()) return {number(n, sub, unit)};
    if (!n.IsSequence() || n.size() == 0) {
      fail(sub, n, "'" + valueText(n) + "' is not " + (scalar_ok ? "a number or " : "") + "a non-empty list of numbers [" + unit + "]");
    }
    std::vector<double> v;
    for (const auto& item : n) v.push_back(number(item, sub, unit));
    return v;
  }

  TaskSpec parse(const YAML::Node& n) const {
    if (!n.IsMap()) fail("", n, "'" + valueText(n) + "' is not a task {type: ..., ...}; types are: " + choiceList<TaskType>(", "));
    if (!n["type"]) fail("", n, "a task needs a 'type'; types are: " + choiceList<TaskType>(", "));
    TaskSpec s;
    const YAML::Node type = n["type"];
    std::vector<std::string> names;
    for (const TypeInfo& t : typeTable()) names.push_back(toString(t.type));
    if (!type.IsScalar() || !parseChoice(type.Scalar(), &s.type)) {
      const std::string v = type.IsScalar() ? type.Scalar() : valueText(type);
      const std::string near = nearestWord(v, names);
      fail("type", type, "unknown task type '" + v + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                             "; types are: " + choiceList<TaskType>(", "));
    }
    s.where = where("", n);
    const TypeInfo& info = *std::find_if(typeTable().begin(), typeTable().end(), [&](const TypeInfo& t) { return t.type == s.type; });
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) fail("", kv.first, "a key must be a name, not '" + clipForMessage(valueText(kv.first)) + "'");
      const std::string k = kv.first.Scalar();
      if (k == "type") continue;
      if (std::find(info.keys.begin(), info.keys.end(), k) == info.keys.end()) {
        const std::string near = nearestWord(k, info.keys);
        fail(k, kv.first, "unknown key '" + k + "' for a " + toString(info.type) + " task" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                             "; its keys are: " + (info.keys.empty() ? std::string("none (ee uses task.space, target and controller.gain)") : join(info.keys)));
      }
    }
    if (n["gain"]) {
      s.gain = numbers(n["gain"], "gain", "1/s", true);
      for (double g : s.gain) if (!(g > 0)) fail("gain", n["gain"], "gains must be > 0 [1/s], got " + valueText(n["gain"]));
      s.gain_where = where("gain", n["gain"]);
    }
    if (n["margin"]) {
      s.margin = number(n["margin"], "margin", "rad | m");
      if (!(s.margin > 0)) fail("margin", n["margin"], "the margin must be > 0 [rad | m], got " + valueText(n["margin"]));
    }
    if (n["axes"]) {
      const YAML::Node a = n["axes"];
      const std::vector<std::string> valid{"roll", "pitch", "yaw"};
      if (!a.IsSequence() || a.size() == 0 || a.size() > 3) fail("axes", a, "'" + valueText(a) + "' is not a list of 1 to 3 of: roll, pitch, yaw");
      s.axes.clear();
      for (const auto& item : a) {
        const auto it = item.IsScalar() ? std::find(valid.begin(), valid.end(), item.Scalar()) : valid.end();
        if (it == valid.end()) fail("axes", item, "'" + valueText(item) + "' is not an axis; axes are: roll, pitch, yaw");
        const int idx = static_cast<int>(it - valid.begin());
        if (std::find(s.axes.begin(), s.axes.end(), idx) != s.axes.end()) fail("axes", item, "axis '" + item.Scalar() + "' is given twice");
        s.axes.push_back(idx);
      }
    }
    if (n["rpy"]) {
      const std::vector<double> v = numbers(n["rpy"], "rpy", "rad", false);
      if (v.size() != 3) fail("rpy", n["rpy"], "expected 3 numbers [roll, pitch, yaw] (rad), got " + valueText(n["rpy"]));
      s.rpy = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (n["yaw"]) s.yaw = number(n["yaw"], "yaw", "rad");
    if (n["q"]) {
      s.q = numbers(n["q"], "q", "rad | m", false);
      s.q_where = where("q", n["q"]);
    }
    return s;
  }

 private:
  const ValueOrigins& origins_;
  std::string key_;
};

}  // namespace

std::vector<TaskSpec> parseTaskList(const YAML::Node& tasks, const ValueOrigins& origins) {
  if (!tasks.IsSequence() || tasks.size() == 0) {
    throw ConfigError(origins.describe("tasks", tasks) + ": expected a non-empty list of tasks {type: ..., ...} in priority order; types are: " +
                      choiceList<TaskType>(", "));
  }
  std::vector<TaskSpec> out;
  int ee = 0;
  for (size_t i = 0; i < tasks.size(); ++i) {
    out.push_back(TaskParser(origins, i).parse(tasks[i]));
    if (out.back().type == TaskType::Ee && ++ee > 1) {
      throw ConfigError(origins.describe("tasks[" + std::to_string(i) + "].type", tasks[i]["type"]) + ": the ee task is given twice; a stack has one ee task");
    }
  }
  if (ee == 0) {
    throw ConfigError(origins.describe("tasks", tasks) + ": the stack has no ee task; add {type: ee} at its priority (the end effector is what a run tracks)");
  }
  return out;
}

std::vector<TaskSpec> defaultTaskList(bool joint_limits) {
  std::vector<TaskSpec> out;
  if (joint_limits) {
    TaskSpec jl;
    jl.type = TaskType::JointLimits;
    jl.where = "the default joint_limits task";
    out.push_back(jl);
  }
  TaskSpec ee;
  ee.type = TaskType::Ee;
  ee.where = "the default ee task";
  out.push_back(ee);
  return out;
}

}  // namespace vmsim
