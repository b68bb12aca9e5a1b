#include "sim/model/mjcf_compat.h"

#include <functional>
#include <map>
#include <set>

#include "core/config/config_schema.h"
#include "core/io/number_format.h"

namespace vmsim {
namespace {

using tinyxml2::XMLElement;

// clang-format off
const std::vector<CompatRule> kRules = {
  {"<option integrator=\"implicitfast\">", "rewritten to integrator=\"implicit\" (2.2.2's implicit-in-velocity integrator; it also linearises the Coriolis forces: a little slower, at least as stable)", true},
  {"<position kv=...> (also in <default>)", "rewritten to <general gainprm=\"kp\" biastype=\"affine\" biasprm=\"0 -kp -kv\">: the same force kp (ctrl - q) - kv q_dot", true},
  {"ranges without limited=... (newer MuJoCo's autolimits default)", "rewritten: <compiler autolimits=\"true\"/> is set (2.2.2 supports it but defaults to false and then refuses every range, ctrlrange and forcerange given without limited)", true},
  {"<camera resolution | focal | focalpixel | principal | principalpixel | sensorsize>", "dropped: the camera keeps fovy (vmsim renders at its own video size)", true},
  {"<compiler assetdir=...>", "rewritten to meshdir and texturedir (where those are not given)", true},
  {"<freejoint align=\"false\">", "dropped (2.2.2 does not align free bodies: the same model)", true},
  {"<position dampratio=...>", "refused: the damping depends on the joint inertia; give kv (= dampratio * 2 sqrt(kp * I)) instead", false},
  {"<position inheritrange=...>", "refused: give ctrlrange (and ctrllimited) explicitly, e.g. the joint's range", false},
  {"<freejoint align=\"true\">", "refused: 2.2.2 cannot align a free body to its inertia frame; remove align and place the body frame yourself", false},
  {"<body gravcomp=...>, <joint actuatorgravcomp=...>", "refused: 2.2.2 has no gravity compensation in the model; remove it (vmsim's torque drive compensates gravity: low_level.gravity_compensation)", false},
  {"<joint actuatorfrcrange=...>", "refused: put the limit on the joint's actuator: forcerange with forcelimited=\"true\"", false},
  {"<frame>", "refused: move the frame's children into its parent body and compose their pos/quat with the frame's", false},
  {"<plugin>, <extension>, <instance>", "refused: MuJoCo 2.2.2 has no engine plugins", false},
  {"<weld site1/site2>, <connect site1/site2>", "refused: use body1/body2 with relpose (weld) or anchor (connect)", false},
  {"<flexcomp>, <flex>, <deformable>, <replicate>, <attach>, <composite> in 3.x form", "refused when 2.2.2's parser rejects them (MuJoCo's own error, with the line)", false},
};
// clang-format on

[[noreturn]] void refuse(const XmlFile& f, const XMLElement& e, const std::string& what, const std::string& todo) {
  throw ConfigError(describeElement(f.path, e) + ": " + what +
                    " is newer than MuJoCo 2.2.2 (the engine vmsim uses) and has no "
                    "equivalent in it: " +
                    todo + " (docs/models.md lists what vmsim rewrites and what it refuses)");
}

// Every element of the file, depth first, with the function applied; the function may rename
// or edit the element but not delete it.
void forEachElement(XMLElement* e, const std::function<void(XMLElement&)>& fn) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    fn(*c);
    forEachElement(c, fn);
  }
}

bool insideDefault(const XMLElement& e) {
  for (const tinyxml2::XMLNode* p = e.Parent(); p; p = p->Parent()) {
    const XMLElement* pe = p->ToElement();
    if (pe && std::string(pe->Name()) == "default") return true;
  }
  return false;
}

// The <default> elements by class name ("main" for the top one) over all files.
using DefaultMap = std::map<std::string, XMLElement*>;
DefaultMap collectDefaults(const std::vector<XmlFile*>& files) {
  DefaultMap out;
  for (XmlFile* f : files) {
    forEachElement(f->doc->RootElement(), [&](XMLElement& e) {
      if (std::string(e.Name()) != "default") return;
      const char* cls = e.Attribute("class");
      const XMLElement* parent = e.Parent() ? e.Parent()->ToElement() : nullptr;
      const bool top = !parent || std::string(parent->Name()) != "default";
      out[cls ? cls : (top ? "main" : "")] = &e;
    });
  }
  return out;
}

// An attribute of <position> as inherited through the class chain of `cls` ("" if none).
std::string inheritedPositionAttr(const DefaultMap& defaults, const std::string& cls, const char* attr) {
  auto it = defaults.find(cls.empty() ? "main" : cls);
  for (XMLElement* d = it == defaults.end() ? nullptr : it->second; d;) {
    if (const XMLElement* p = d->FirstChildElement("position")) {
      if (const char* v = p->Attribute(attr)) return v;
    }
    const tinyxml2::XMLNode* up = d->Parent();
    d = up && up->ToElement() && std::string(up->ToElement()->Name()) == "default"
            ? const_cast<XMLElement*>(up->ToElement())
            : nullptr;
  }
  return "";
}

// The class an element of <default class=...> or an actuator uses.
std::string classOf(const XMLElement& e) {
  if (insideDefault(e)) {
    const XMLElement* d = e.Parent()->ToElement();
    const char* c = d->Attribute("class");
    return c ? c : "main";
  }
  const char* c = e.Attribute("class");
  return c ? c : "main";
}

double numberOr(const std::string& s, double fallback) {
  if (s.empty()) return fallback;
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    return fallback;
  }
}

class Rewriter {
 public:
  Rewriter(const std::vector<XmlFile*>& files, std::vector<std::string>* warnings)
      : files_(files), warnings_(warnings) {
    // Resolve the class defaults of <position> before any of them is rewritten.
    const DefaultMap defaults = collectDefaults(files);
    for (const auto& entry : defaults) {
      const std::string& cls = entry.first;
      position_kp_[cls] = inheritedPositionAttr(defaults, cls, "kp");
      position_kv_[cls] = inheritedPositionAttr(defaults, cls, "kv");
    }
  }

  void run() {
    for (XmlFile* f : files_) {
      file_ = f;
      forEachElement(f->doc->RootElement(), [this](XMLElement& e) { visit(e); });
    }
    autolimits();
  }

 private:
  const std::vector<XmlFile*>& files_;
  std::vector<std::string>* warnings_;
  std::map<std::string, std::string> position_kp_, position_kv_;  // class -> inherited text
  XmlFile* file_ = nullptr;
  std::set<std::string> warned_;  // one warning per rule and file
  bool range_without_limited_ = false;
  const XMLElement* first_unlimited_ = nullptr;
  const XmlFile* first_unlimited_file_ = nullptr;
  bool autolimits_given_ = false;

  void warn(const XMLElement& e, const std::string& rule, const std::string& msg) {
    file_->changed = true;
    if (!warned_.insert(file_->path + "|" + rule).second) return;
    warnings_->push_back(describeElement(file_->path, e) + ": " + msg +
                         " (MuJoCo 2.2.2 lacks it; vmsim rewrote it in memory, the file is unchanged)");
  }

  void visit(XMLElement& e) {
    const std::string name = e.Name();
    if (name == "option")
      option(e);
    else if (name == "position")
      position(e);
    else if (name == "camera")
      camera(e);
    else if (name == "compiler")
      compiler(e);
    else if (name == "freejoint")
      freejoint(e);
    else if (name == "body" && e.Attribute("gravcomp"))
      refuse(*file_, e, "<body gravcomp>",
             "remove gravcomp (vmsim's torque drive compensates gravity: low_level.gravity_compensation)");
    else if (name == "joint")
      joint(e);
    else if (name == "frame")
      refuse(*file_, e, "<frame>",
             "move its children into the parent body and compose their pos/quat with the frame's");
    else if (name == "plugin" || name == "extension" || name == "instance")
      refuse(*file_, e, "<" + name + ">", "remove it; MuJoCo 2.2.2 has no engine plugins");
    else if ((name == "weld" || name == "connect") && (e.Attribute("site1") || e.Attribute("site2"))) {
      refuse(*file_, e, "<" + name + " site1/site2>",
             std::string("use body1/body2 with ") + (name == "weld" ? "relpose" : "anchor"));
    }
    noteRanges(e);
  }

  void option(XMLElement& e) {
    const char* integ = e.Attribute("integrator");
    if (integ && std::string(integ) == "implicitfast") {
      e.SetAttribute("integrator", "implicit");
      warn(e, "implicitfast", "integrator=\"implicitfast\" (MuJoCo >= 3.0) rewritten to \"implicit\"");
    }
  }

  void position(XMLElement& e) {
    if (e.Attribute("dampratio"))
      refuse(*file_, e, "<position dampratio>",
             "give kv instead (kv = dampratio * 2 sqrt(kp * I), I the joint's inertia)");
    if (e.Attribute("inheritrange"))
      refuse(*file_, e, "<position inheritrange>",
             "give ctrlrange (and ctrllimited=\"true\") explicitly, e.g. the joint's range");
    const std::string cls = classOf(e);
    const char* own_kv = e.Attribute("kv");
    const std::string kv_text = own_kv ? own_kv : position_kv_[cls];
    const double kv = numberOr(kv_text, 0.0);
    if (kv == 0.0 && !own_kv) return;  // a plain 2.2.2 position actuator
    const char* own_kp = e.Attribute("kp");
    const std::string kp_text = own_kp ? own_kp : position_kp_[cls];
    const double kp = numberOr(kp_text, 1.0);  // MuJoCo's default kp
    e.SetName("general");
    e.DeleteAttribute("kp");
    e.DeleteAttribute("kv");
    e.SetAttribute("biastype", "affine");
    e.SetAttribute("gainprm", formatNumber(kp).c_str());
    e.SetAttribute("biasprm", ("0 " + formatNumber(-kp) + " " + formatNumber(-kv)).c_str());
    warn(e, "position kv",
         "<position kv> (MuJoCo >= 2.3.3) rewritten to <general gainprm=\"kp\" biastype=\"affine\" biasprm=\"0 -kp "
         "-kv\"> (kp = " +
             formatNumber(kp) + ", kv = " + formatNumber(kv) + ", the same force)");
  }

  void camera(XMLElement& e) {
    bool dropped = false;
    for (const char* a : {"resolution", "focal", "focalpixel", "principal", "principalpixel", "sensorsize"}) {
      if (e.Attribute(a)) {
        e.DeleteAttribute(a);
        dropped = true;
      }
    }
    if (dropped) warn(e, "camera", "camera resolution/intrinsics (MuJoCo >= 2.3.7) dropped; the camera keeps its fovy");
  }

  void compiler(XMLElement& e) {
    if (e.Attribute("autolimits")) autolimits_given_ = true;
    if (const char* dir = e.Attribute("assetdir")) {
      const std::string d = dir;
      if (!e.Attribute("meshdir")) e.SetAttribute("meshdir", d.c_str());
      if (!e.Attribute("texturedir")) e.SetAttribute("texturedir", d.c_str());
      e.DeleteAttribute("assetdir");
      warn(e, "assetdir", "<compiler assetdir> (MuJoCo >= 2.3.0) rewritten to meshdir and texturedir");
    }
  }

  void freejoint(XMLElement& e) {
    const char* align = e.Attribute("align");
    if (!align) return;
    if (std::string(align) == "true")
      refuse(*file_, e, "<freejoint align=\"true\">",
             "remove align and place the body frame at its inertia frame yourself");
    e.DeleteAttribute("align");
    warn(e, "align", "<freejoint align=\"false\"> (MuJoCo >= 3.1) dropped; it is 2.2.2's behaviour");
  }

  void joint(XMLElement& e) {
    if (e.Attribute("actuatorfrcrange"))
      refuse(*file_, e, "<joint actuatorfrcrange>",
             "put the limit on the joint's actuator: forcerange with forcelimited=\"true\"");
    if (e.Attribute("actuatorgravcomp"))
      refuse(*file_, e, "<joint actuatorgravcomp>",
             "remove it (vmsim's torque drive compensates gravity: low_level.gravity_compensation)");
  }

  // A range given where neither the element nor (for simplicity) any default sets limited.
  void noteRanges(const XMLElement& e) {
    const std::string name = e.Name();
    const bool actuator = e.Attribute("ctrlrange") || e.Attribute("forcerange");
    auto unlimited = [&](const char* range, const char* limited) {
      return e.Attribute(range) && !e.Attribute(limited);
    };
    const bool joint_like = name == "joint" || name == "fixed" || name == "spatial";
    if ((joint_like && unlimited("range", "limited")) ||
        (actuator && (unlimited("ctrlrange", "ctrllimited") || unlimited("forcerange", "forcelimited")))) {
      if (!range_without_limited_) {
        first_unlimited_ = &e;
        first_unlimited_file_ = file_;
      }
      range_without_limited_ = true;
    }
  }

  void autolimits() {
    if (!range_without_limited_ || autolimits_given_) return;
    XmlFile* main = files_.front();
    XMLElement* root = main->doc->RootElement();
    XMLElement* c = root->FirstChildElement("compiler");
    if (!c) {
      c = main->doc->NewElement("compiler");
      root->InsertFirstChild(c);
    }
    c->SetAttribute("autolimits", "true");
    main->changed = true;
    warnings_->push_back(
        describeElement(first_unlimited_file_->path, *first_unlimited_) +
        ": ranges without limited=\"true\" (newer MuJoCo's autolimits default): vmsim set <compiler "
        "autolimits=\"true\"/> so "
        "they apply (MuJoCo 2.2.2 defaults it to false and refuses such ranges; the file is unchanged)");
  }
};

}  // namespace

const std::vector<CompatRule>& mjcfCompatRules() { return kRules; }

void rewriteForMujoco222(const std::vector<XmlFile*>& files, std::vector<std::string>* warnings) {
  if (files.empty()) return;
  Rewriter(files, warnings).run();
}

}  // namespace vmsim
