#include "sim/model/urdf_check.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/config/config_schema.h"
#include "core/io/number_format.h"

namespace vmsim {
namespace {

using tinyxml2::XMLElement;

const char* const kJointTypes =
    "revolute, continuous, prismatic, fixed, planar, floating (from the link 'world' only); lower case, no spaces";

bool isMoving(const std::string& type) { return type != "fixed"; }
bool hasAxis(const std::string& type) { return type != "fixed" && type != "floating"; }
bool needsLimit(const std::string& type) { return type == "revolute" || type == "prismatic"; }

// kMaxUrdfMagnitude as the messages write it.
std::string bound(const char* unit) { return std::string("|x| <= 1e6") + (*unit ? " " : "") + unit; }

class UrdfChecker {
 public:
  explicit UrdfChecker(const XmlFile& f) : f_(f) {}

  void run() {
    const XMLElement& robot = *f_.doc->RootElement();
    for (const XMLElement* e = robot.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "link") link(*e);
      if (tag == "joint") jointNames(*e);
    }
    if (links_.empty()) {
      throw ConfigError(describeElement(f_.path, robot) +
                        ": the URDF has no <link>; a robot is a tree of links connected by joints");
    }
    for (const XMLElement* e = robot.FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) joint(*e);
    tree();
    masses();
  }

 private:
  const XmlFile& f_;
  std::map<std::string, const XMLElement*> links_, joints_;
  std::vector<std::string> link_order_;
  std::map<std::string, const XMLElement*> joint_to_child_;   // child link -> its joint
  std::map<std::string, std::vector<std::string>> children_;  // parent link -> child links
  std::map<std::string, std::string> joint_type_;             // joint name -> type

  [[noreturn]] void fail(const XMLElement& e, const char* attr, const std::string& problem,
                         const std::string& allowed) const {
    throw ConfigError(describeAttribute(f_.path, e, attr) + ": " + problem + "; allowed: " + allowed);
  }

  // The attribute's numbers: `count` of them, finite, within the bound (and `rule` when given).
  std::vector<double> numbers(const XMLElement& e, const char* attr, size_t count, const char* unit) const {
    std::vector<double> v;
    const std::string allowed =
        (count == 1 ? std::string("a finite number") : std::to_string(count) + " finite numbers") + ", " + bound(unit);
    if (!readNumbers(e.Attribute(attr), &v)) fail(e, attr, "not a list of numbers", allowed);
    if (v.size() != count) fail(e, attr, std::to_string(v.size()) + (v.size() == 1 ? " number" : " numbers"), allowed);
    for (double x : v) {
      if (!std::isfinite(x) || std::abs(x) > kMaxUrdfMagnitude) fail(e, attr, "out of range", allowed);
    }
    return v;
  }

  // An optional number attribute with a lower bound (inclusive, or exclusive when `strict`).
  void atLeast(const XMLElement& e, const char* attr, double lo, bool strict, const char* unit) const {
    if (!e.Attribute(attr)) return;
    const double v = numbers(e, attr, 1, unit)[0];
    if (strict ? !(v > lo) : !(v >= lo)) {
      fail(e, attr, "out of range",
           std::string("a number ") + (strict ? "> " : ">= ") + formatNumber(lo) + ", " + bound(unit));
    }
  }

  void origin(const XMLElement& parent) const {
    for (const XMLElement* o = parent.FirstChildElement("origin"); o; o = o->NextSiblingElement("origin")) {
      if (o->Attribute("xyz")) numbers(*o, "xyz", 3, "m");
      if (o->Attribute("rpy")) numbers(*o, "rpy", 3, "rad");
    }
  }

  void name(const XMLElement& e, std::map<std::string, const XMLElement*>* seen, const char* what) {
    const char* n = e.Attribute("name");
    if (!n || !*n) fail(e, "name", "no name", std::string("a name, unique among the ") + what);
    const auto it = seen->find(n);
    if (it != seen->end()) {
      fail(e, "name",
           std::string("the name of another ") + e.Name() + " (line " + std::to_string(it->second->GetLineNum()) + ")",
           std::string("a name unique among the ") + what);
    }
    (*seen)[n] = &e;
  }

  void link(const XMLElement& e) {
    name(e, &links_, "links");
    link_order_.push_back(e.Attribute("name"));
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "inertial") inertial(*c);
      if (tag == "visual" || tag == "collision") {
        origin(*c);
        if (const XMLElement* g = c->FirstChildElement("geometry")) geometry(*g);
      }
    }
  }

  void inertial(const XMLElement& e) const {
    origin(e);
    if (const XMLElement* m = e.FirstChildElement("mass")) {
      if (!m->Attribute("value")) fail(*m, "value", "missing", "a mass >= 0 kg, " + bound("kg"));
      atLeast(*m, "value", 0, false, "kg");
    }
    if (const XMLElement* i = e.FirstChildElement("inertia")) {
      for (const char* a : {"ixx", "iyy", "izz"}) atLeast(*i, a, 0, false, "kg m^2");
      for (const char* a : {"ixy", "ixz", "iyz"}) {
        if (i->Attribute(a)) numbers(*i, a, 1, "kg m^2");
      }
    }
  }

  void geometry(const XMLElement& g) const {
    for (const XMLElement* s = g.FirstChildElement(); s; s = s->NextSiblingElement()) {
      const std::string tag = s->Name();
      if (tag == "box" && s->Attribute("size")) {
        for (double v : numbers(*s, "size", 3, "m")) {
          if (!(v > 0)) fail(*s, "size", "a size <= 0", "3 numbers > 0 m, " + bound("m"));
        }
      }
      if (tag == "cylinder" || tag == "sphere") {
        atLeast(*s, "radius", 0, true, "m");
        atLeast(*s, "length", 0, true, "m");
      }
      if (tag == "mesh" && s->Attribute("scale")) {
        for (double v : numbers(*s, "scale", 3, "")) {
          if (v == 0) fail(*s, "scale", "a zero scale", "3 numbers, none zero, " + bound(""));
        }
      }
    }
  }

  void jointNames(const XMLElement& e) { name(e, &joints_, "joints"); }

  const std::string& linkOf(const XMLElement& j, const char* tag) const {
    const XMLElement* e = j.FirstChildElement(tag);
    if (!e) {
      throw ConfigError(describeNamedElement(f_.path, j) + ": no <" + tag +
                        " link=\"...\"/>; a joint names its parent and its child link");
    }
    const char* l = e->Attribute("link");
    const auto it = links_.find(l ? l : "");
    if (it == links_.end()) {
      const std::string near = nearestWord(l ? l : "", link_order_);
      fail(*e, "link", "no such link" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)"),
           "the name of a <link> of the file");
    }
    return it->first;
  }

  void joint(const XMLElement& e) {
    const char* t = e.Attribute("type");
    const std::string type = t ? t : "";
    if (!t || (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed" &&
               type != "planar" && type != "floating")) {
      fail(e, "type", t ? "not a URDF joint type" : "missing", kJointTypes);
    }
    joint_type_[e.Attribute("name")] = type;
    const std::string& parent = linkOf(e, "parent");
    const std::string& child = linkOf(e, "child");
    if (parent == child) fail(*e.FirstChildElement("child"), "link", "the joint's parent link", "another link");
    const auto before = joint_to_child_.find(child);
    if (before != joint_to_child_.end()) {
      fail(*e.FirstChildElement("child"), "link",
           "already the child of joint '" + clipForMessage(before->second->Attribute("name")) + "' (line " +
               std::to_string(before->second->GetLineNum()) + ")",
           "a link that is the child of one joint only (a URDF is a tree)");
    }
    if (type == "floating" && parent != "world") {
      fail(e, "type", "a floating joint from the link '" + clipForMessage(parent) + "'",
           "floating joints from the link 'world' only (MuJoCo frees top-level bodies only); "
           "for a vehicle use vehicle.type floating (docs/vehicles.md)");
    }
    joint_to_child_[child] = &e;
    children_[parent].push_back(child);
    origin(e);
    jointAxisAndLimits(e, type);
  }

  void jointAxisAndLimits(const XMLElement& e, const std::string& type) const {
    const XMLElement* axis = e.FirstChildElement("axis");
    if (axis && hasAxis(type) && axis->Attribute("xyz")) {
      const std::vector<double> a = numbers(*axis, "xyz", 3, "");
      if (std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) < 1e-9)
        fail(*axis, "xyz", "a zero axis", "a direction of norm >= 1e-9 (MuJoCo normalises it)");
    }
    if (const XMLElement* d = e.FirstChildElement("dynamics")) {
      atLeast(*d, "damping", 0, false, "");
      atLeast(*d, "friction", 0, false, "");
    }
    const XMLElement* lim = e.FirstChildElement("limit");
    if (!needsLimit(type)) return;
    const std::string unit = type == "revolute" ? "rad" : "m";
    const std::string range = "<limit lower=\"..\" upper=\"..\"/> with lower <= upper (" + unit + ", " +
                              bound(unit.c_str()) + ")" +
                              (type == "revolute" ? "; a joint without limits is type continuous" : "");
    if (!lim) fail(e, "type", "a " + type + " joint without <limit>", range);
    for (const char* a : {"lower", "upper"}) {
      if (!lim->Attribute(a)) fail(*lim, a, "missing (ROS reads 0, MuJoCo an unlimited joint)", range);
      numbers(*lim, a, 1, unit.c_str());
    }
    if (lim->DoubleAttribute("lower") > lim->DoubleAttribute("upper"))
      fail(*lim, "lower", "above upper = '" + clipForMessage(lim->Attribute("upper")) + "'", range);
    atLeast(*lim, "effort", 0, false, "N m | N");
    atLeast(*lim, "velocity", 0, false, "rad/s | m/s");
  }

  // One root, every link below it, the size and depth bounds.
  void tree() const {
    std::vector<std::string> roots;
    for (const std::string& l : link_order_)
      if (!joint_to_child_.count(l)) roots.push_back(l);
    if (roots.size() > 1) {
      fail(*links_.at(roots[1]), "name",
           "a second root link (no joint has it as its child; the first root is '" + clipForMessage(roots[0]) + "')",
           "one root link: every other link is the child of a joint (a URDF is one tree)");
    }
    if (link_order_.size() > static_cast<size_t>(kMaxUrdfLinks)) {
      fail(*links_.at(link_order_[static_cast<size_t>(kMaxUrdfLinks)]), "name",
           "link " + std::to_string(kMaxUrdfLinks + 1) + " of " + std::to_string(link_order_.size()),
           "at most " + std::to_string(kMaxUrdfLinks) + " links");
    }
    if (roots.empty()) {
      fail(*links_.at(link_order_.front()), "name", "on a loop of joints (every link is a child)",
           "a tree: one root link that is no joint's child");
    }
    std::map<std::string, int> depth{{roots[0], 0}};
    std::vector<std::string> todo{roots[0]};
    while (!todo.empty()) {
      const std::string l = todo.back();
      todo.pop_back();
      const auto it = children_.find(l);
      if (it == children_.end()) continue;
      for (const std::string& c : it->second) {
        depth[c] = depth[l] + 1;
        if (depth[c] > kMaxUrdfDepth) {
          fail(*joint_to_child_.at(c), "name", "joint " + std::to_string(depth[c]) + " below the root link",
               "at most " + std::to_string(kMaxUrdfDepth) + " joints from the root to any link");
        }
        todo.push_back(c);
      }
    }
    for (const std::string& l : link_order_) {
      if (!depth.count(l)) {
        fail(*links_.at(l), "name", "not below the root link '" + clipForMessage(roots[0]) + "' (on a loop of joints)",
             "a tree: every link hangs from the root link");
      }
    }
  }

  double ownMass(const std::string& link) const {
    const XMLElement* in = links_.at(link)->FirstChildElement("inertial");
    const XMLElement* m = in ? in->FirstChildElement("mass") : nullptr;
    return m ? m->DoubleAttribute("value") : 0.0;
  }

  // The mass of a link and of the links fixed to it (what moves with its joint as one body).
  double weldedMass(const std::string& link) const {
    double sum = ownMass(link);
    const auto it = children_.find(link);
    if (it == children_.end()) return sum;
    for (const std::string& c : it->second) {
      const XMLElement* j = joint_to_child_.at(c);
      if (!isMoving(joint_type_.at(j->Attribute("name")))) sum += weldedMass(c);
    }
    return sum;
  }

  void masses() const {
    for (const std::string& l : link_order_) {
      const auto j = joint_to_child_.find(l);
      if (j == joint_to_child_.end() || !isMoving(joint_type_.at(j->second->Attribute("name")))) continue;
      if (weldedMass(l) > 0) continue;
      const XMLElement& e = *links_.at(l);
      const XMLElement* in = e.FirstChildElement("inertial");
      const XMLElement* m = in ? in->FirstChildElement("mass") : nullptr;
      const std::string problem =
          "link '" + clipForMessage(l) + "' is moved by joint '" + clipForMessage(j->second->Attribute("name")) +
          "' (line " + std::to_string(j->second->GetLineNum()) + ") but has no mass, nor have the links fixed to it";
      const std::string allowed = "a mass > 0 kg (<inertial><mass value=\"...\"/>) on a link moved by a joint";
      if (m) fail(*m, "value", problem, allowed);
      throw ConfigError(describeNamedElement(f_.path, e) + ": " + problem + "; allowed: " + allowed);
    }
  }
};

}  // namespace

void checkUrdf(const XmlFile& urdf) { UrdfChecker(urdf).run(); }

}  // namespace vmsim
