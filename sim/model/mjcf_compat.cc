#include "sim/model/mjcf_compat.h"

#include <algorithm>
#include <cmath>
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

// The <default> elements by class name ("main" for the top one) over all files, with their file.
using DefaultMap = std::map<std::string, std::pair<XMLElement*, const XmlFile*>>;
DefaultMap collectDefaults(const std::vector<XmlFile*>& files) {
  DefaultMap out;
  for (XmlFile* f : files) {
    forEachElement(f->doc->RootElement(), [&](XMLElement& e) {
      if (std::string(e.Name()) != "default") return;
      const char* cls = e.Attribute("class");
      const XMLElement* parent = e.Parent() ? e.Parent()->ToElement() : nullptr;
      const bool top = !parent || std::string(parent->Name()) != "default";
      out[cls ? cls : (top ? "main" : "")] = {&e, f};
    });
  }
  return out;
}

// An attribute's text and where it is given: the element itself or a class default.
struct GivenAttr {
  std::string text;  // "" if nowhere
  const XMLElement* at = nullptr;
  const XmlFile* file = nullptr;
};

// An attribute of <position> as inherited through the class chain of `cls`.
GivenAttr inheritedPositionAttr(const DefaultMap& defaults, const std::string& cls, const char* attr) {
  auto it = defaults.find(cls.empty() ? "main" : cls);
  if (it == defaults.end()) return {};
  const XmlFile* file = it->second.second;
  for (const XMLElement* d = it->second.first; d;) {
    if (const XMLElement* p = d->FirstChildElement("position")) {
      if (const char* v = p->Attribute(attr)) return {v, p, file};
    }
    const tinyxml2::XMLNode* up = d->Parent();
    d = up && up->ToElement() && std::string(up->ToElement()->Name()) == "default" ? up->ToElement() : nullptr;
  }
  return {};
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

// A <position> gain vmsim rewrites: one finite number >= 0, else a ConfigError at its line.
double gain(const GivenAttr& a, const char* attr, double fallback, const XmlFile& user_file, const XMLElement& user) {
  if (!a.at) return fallback;
  std::vector<double> v;
  if (readNumbers(a.text.c_str(), &v) && v.size() == 1 && std::isfinite(v[0]) && v[0] >= 0) return v[0];
  const bool kp = std::string(attr) == "kp";
  throw ConfigError(describeAttribute(a.file->path, *a.at, attr) + ": not a gain vmsim can rewrite; allowed: one " +
                    "finite number >= 0 (" + (kp ? "N/m or N m/rad" : "N s/m or N m s/rad") +
                    "; vmsim rewrites <position kv> for MuJoCo 2.2.2 with it)" +
                    (a.at != &user ? "; used by " + describeElement(user_file.path, user) : std::string()));
}

// Where one rewrite applied, for its warning.
struct Occurrence {
  std::string file;
  int line = 0;
  std::string detail;  // e.g. "kp = 50, kv = 5" ("" when the rule has none)
};

// "a.xml:3, 7; b.xml:4" (files in order of appearance).
std::string lineList(const std::vector<Occurrence>& occ) {
  std::vector<std::pair<std::string, std::string>> files;  // file -> "3, 7"
  for (const Occurrence& o : occ) {
    auto it = std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.first == o.file; });
    if (it == files.end())
      files.emplace_back(o.file, std::to_string(o.line));
    else
      it->second += ", " + std::to_string(o.line);
  }
  std::string s;
  for (const auto& f : files) s += (s.empty() ? "" : "; ") + f.first + ":" + f.second;
  return s;
}

// " (line 12: kp = 50, kv = 5; ...)" for the occurrences with a detail.
std::string detailList(const std::vector<Occurrence>& occ) {
  std::string s;
  const bool one_file = std::all_of(occ.begin(), occ.end(), [&](const Occurrence& o) { return o.file == occ[0].file; });
  for (const Occurrence& o : occ) {
    if (o.detail.empty()) continue;
    s += (s.empty() ? " (" : "; ") + (one_file ? "line " : o.file + ":") + std::to_string(o.line) + ": " + o.detail;
  }
  return s.empty() ? s : s + ")";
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
    for (const Rule& r : rules_) {
      warnings_->push_back(
          lineList(r.where) + ": " + r.what + detailList(r.where) +
          (r.autolimits ? "" : " (MuJoCo 2.2.2 lacks it; vmsim rewrote it in memory, the file is unchanged)"));
    }
  }

 private:
  // One kind of rewrite and every place it applied: one warning.
  struct Rule {
    std::string key;
    std::string what;
    std::vector<Occurrence> where;
    bool autolimits = false;
  };
  const std::vector<XmlFile*>& files_;
  std::vector<std::string>* warnings_;
  std::map<std::string, GivenAttr> position_kp_, position_kv_;  // class -> inherited attribute
  XmlFile* file_ = nullptr;
  std::vector<Rule> rules_;  // in order of first appearance
  std::vector<Occurrence> ranges_without_limited_;
  bool autolimits_given_ = false;

  // Records a rewrite of `rule` at line `line` of the current file; `what` (the same for every
  // occurrence) starts with the element, e.g. "<option>: integrator=...".
  void warn(int line, const std::string& rule, const std::string& what, const std::string& detail = "") {
    file_->changed = true;
    auto it = std::find_if(rules_.begin(), rules_.end(), [&](const Rule& r) { return r.key == rule; });
    if (it == rules_.end()) it = rules_.insert(rules_.end(), Rule{rule, what, {}, false});
    it->where.push_back({file_->path, line, detail});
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
      warn(e.GetLineNum(), "implicitfast",
           "<option>: integrator=\"implicitfast\" (MuJoCo >= 3.0) rewritten to \"implicit\"");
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
    const GivenAttr kv_given = own(e, "kv", position_kv_[cls]);
    if (!kv_given.at) return;  // a plain 2.2.2 position actuator
    const double kv = gain(kv_given, "kv", 0.0, *file_, e);
    const double kp = gain(own(e, "kp", position_kp_[cls]), "kp", 1.0, *file_, e);  // 1: MuJoCo's default kp
    if (kv == 0.0 && kv_given.at != &e) return;  // a class's kv of 0: nothing to rewrite
    e.SetName("general");
    e.DeleteAttribute("kp");
    e.DeleteAttribute("kv");
    e.SetAttribute("biastype", "affine");
    e.SetAttribute("gainprm", formatNumber(kp).c_str());
    e.SetAttribute("biasprm", ("0 " + formatNumber(-kp) + " " + formatNumber(-kv)).c_str());
    warn(e.GetLineNum(), "position kv",
         "<position kv> (MuJoCo >= 2.3.3) rewritten to <general gainprm=\"kp\" biastype=\"affine\" biasprm=\"0 -kp "
         "-kv\">, the same force kp (ctrl - q) - kv q_dot",
         "kp = " + formatNumber(kp) + ", kv = " + formatNumber(kv));
  }

  void camera(XMLElement& e) {
    bool dropped = false;
    for (const char* a : {"resolution", "focal", "focalpixel", "principal", "principalpixel", "sensorsize"}) {
      if (e.Attribute(a)) {
        e.DeleteAttribute(a);
        dropped = true;
      }
    }
    if (dropped)
      warn(e.GetLineNum(), "camera",
           "<camera>: resolution/intrinsics (MuJoCo >= 2.3.7) dropped; the camera keeps its fovy");
  }

  void compiler(XMLElement& e) {
    if (e.Attribute("autolimits")) autolimits_given_ = true;
    if (const char* dir = e.Attribute("assetdir")) {
      const std::string d = dir;
      if (!e.Attribute("meshdir")) e.SetAttribute("meshdir", d.c_str());
      if (!e.Attribute("texturedir")) e.SetAttribute("texturedir", d.c_str());
      e.DeleteAttribute("assetdir");
      warn(e.GetLineNum(), "assetdir", "<compiler assetdir> (MuJoCo >= 2.3.0) rewritten to meshdir and texturedir");
    }
  }

  void freejoint(XMLElement& e) {
    const char* align = e.Attribute("align");
    if (!align) return;
    if (std::string(align) == "true")
      refuse(*file_, e, "<freejoint align=\"true\">",
             "remove align and place the body frame at its inertia frame yourself");
    e.DeleteAttribute("align");
    warn(e.GetLineNum(), "align", "<freejoint align=\"false\"> (MuJoCo >= 3.1) dropped; it is 2.2.2's behaviour");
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
      ranges_without_limited_.push_back({file_->path, e.GetLineNum(), ""});
    }
  }

  void autolimits() {
    if (ranges_without_limited_.empty() || autolimits_given_) return;
    XmlFile* main = files_.front();
    XMLElement* root = main->doc->RootElement();
    XMLElement* c = root->FirstChildElement("compiler");
    if (!c) {
      c = main->doc->NewElement("compiler");
      root->InsertFirstChild(c);
    }
    c->SetAttribute("autolimits", "true");
    main->changed = true;
    rules_.push_back({"autolimits",
                      "ranges without limited=\"true\" (newer MuJoCo's autolimits default): vmsim set <compiler "
                      "autolimits=\"true\"/> so they apply (MuJoCo 2.2.2 defaults it to false and refuses such ranges; "
                      "the file is unchanged)",
                      ranges_without_limited_, true});
  }

  // The element's own attribute, else the class's.
  GivenAttr own(const XMLElement& e, const char* attr, const GivenAttr& inherited) const {
    if (const char* v = e.Attribute(attr)) return {v, &e, file_};
    return inherited;
  }
};

}  // namespace

const std::vector<CompatRule>& mjcfCompatRules() { return kRules; }

void rewriteForMujoco222(const std::vector<XmlFile*>& files, std::vector<std::string>* warnings) {
  if (files.empty()) return;
  Rewriter(files, warnings).run();
}

}  // namespace vmsim
