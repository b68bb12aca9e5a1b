#include "sim/model/load_error.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "core/config/config_schema.h"
#include "sim/model/kinematic_chain.h"

namespace vmsim {
namespace fs = std::filesystem;
namespace {

using tinyxml2::XMLElement;

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  std::string out;
  for (char c : s)
    if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
  return out;
}

void replaceAll(std::string* s, const std::string& from, const std::string& to) {
  for (size_t at = s->find(from); at != std::string::npos; at = s->find(from, at + to.size()))
    s->replace(at, from.size(), to);
}

// The line MuJoCo named ("line = 12", "Element 'x', line 12"); 0 when it named none (or line 0).
int mujocoLine(const std::string& s) {
  for (const char* mark : {"line = ", ", line "}) {
    const size_t at = s.rfind(mark);
    if (at == std::string::npos) continue;
    const int line = std::atoi(s.c_str() + at + std::string(mark).size());
    if (line > 0) return line;
  }
  return 0;
}

// The object MuJoCo names: "Object name = NAME, id = N" ("" when none).
std::string objectName(const std::string& s) {
  const size_t at = s.find("Object name = ");
  const size_t id = s.rfind(", id = ");
  if (at == std::string::npos || id == std::string::npos || id < at + 14) return "";
  return s.substr(at + 14, id - at - 14);
}

// The first element that starts on `line` of any file, preferring one named `name`.
std::string elementOnLine(const std::vector<std::unique_ptr<XmlFile>>& files, int line, const std::string& name) {
  std::string first;
  for (const auto& f : files) {
    std::vector<const XMLElement*> todo{f->doc->RootElement()};
    while (!todo.empty()) {
      const XMLElement* e = todo.back();
      todo.pop_back();
      if (e->GetLineNum() == line) {
        const char* n = e->Attribute("name");
        if (!name.empty() && n && name == n) return describeNamedElement(f->path, *e);
        if (first.empty()) first = describeNamedElement(f->path, *e);
      }
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
    }
  }
  return first;
}

// The elements that can hold an object of MuJoCo's type ("body", "joint", ...).
std::set<std::string> tagsOf(const std::string& type) {
  static const std::map<std::string, std::set<std::string>> tags = {
      {"body", {"body", "link"}}, {"joint", {"joint", "freejoint"}},
      {"key", {"key"}},           {"geom", {"geom"}},
      {"site", {"site"}},         {"mesh", {"mesh"}},
      {"camera", {"camera"}}};
  const auto it = tags.find(type);
  return it == tags.end() ? std::set<std::string>() : it->second;
}

void collectNamed(const std::string& path, const XMLElement& e, const std::string& name,
                  const std::set<std::string>& tags, std::vector<std::string>* out) {
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const char* n = c->Attribute("name");
    if (n && name == n && (tags.empty() || tags.count(c->Name()))) out->push_back(describeNamedElement(path, *c));
    collectNamed(path, *c, name, tags, out);
  }
}

// The elements named as MuJoCo's object, of the type its message names; *repeated for
// "repeated name in TYPE array" (then *type is TYPE).
std::vector<std::string> namedElements(const std::string& s, const std::vector<std::unique_ptr<XmlFile>>& files,
                                       bool* repeated, std::string* type) {
  const std::string name = objectName(s);
  if (name.empty()) return {};
  char t[64] = "";
  const size_t rep = s.find("repeated name in ");
  *repeated = rep != std::string::npos && std::sscanf(s.c_str() + rep, "repeated name in %63s array", t) == 1;
  *type = t;
  std::set<std::string> tags = tagsOf(*type);
  if (tags.empty()) tags = tagsOf(s.find("joint") != std::string::npos ? "joint" : "body");
  std::vector<std::string> found;
  for (const auto& f : files) collectNamed(f->path, *f->doc->RootElement(), name, tags, &found);
  return found;
}

std::string nameList(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size() && i < 40; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > 40) s += ", ... (" + std::to_string(names.size()) + " in all)";
  return s;
}

// What each value of a keyframe field belongs to, one entry per value.
std::vector<std::string> fieldOwners(const mjModel* m, const std::string& field, std::string* what) {
  std::vector<std::string> owners;
  const bool qpos = field == "qpos";
  if (qpos || field == "qvel") {
    *what = qpos ? "one per joint coordinate, in model order" : "one per degree of freedom, in model order";
    for (int j = 0; j < m->njnt; ++j) {
      const int t = m->jnt_type[j];
      const int n = t == mjJNT_FREE ? (qpos ? 7 : 6) : t == mjJNT_BALL ? (qpos ? 4 : 3) : 1;
      for (int k = 0; k < n; ++k) owners.push_back(jointName(m, j));
    }
  } else if (field == "ctrl") {
    *what = "one per actuator, in model order";
    for (int a = 0; a < m->nu; ++a) {
      const char* n = mj_id2name(m, mjOBJ_ACTUATOR, a);
      owners.push_back(n && *n ? n : "actuator" + std::to_string(a));
    }
  } else if (field == "mpos" || field == "mquat") {
    *what = field == "mpos" ? "3 per mocap body" : "4 per mocap body";
    for (int b = 0; b < m->nbody; ++b) {
      if (m->body_mocapid[b] < 0) continue;
      for (int k = 0; k < (field == "mpos" ? 3 : 4); ++k) owners.push_back(bodyName(m, b));
    }
  } else {
    *what = "one per actuator activation";
    for (int a = 0; a < m->na; ++a) owners.push_back("act" + std::to_string(a));
  }
  return owners;
}

}  // namespace

ExplainedLoadError explainLoadError(const std::string& mujoco_message,
                                    const std::vector<std::unique_ptr<XmlFile>>& files,
                                    const std::vector<MeshFile>& meshes) {
  ExplainedLoadError out;
  out.text = oneLine(mujoco_message);
  for (const MeshFile& m : meshes) {
    replaceAll(&out.text, m.vfs_name, m.path);
    replaceAll(&out.text, fs::path(m.vfs_name).stem().string(), m.path);  // the mesh asset named after it
  }
  const std::string s = out.text;
  bool repeated = false;
  std::string type;
  const std::vector<std::string> found = namedElements(s, files, &repeated, &type);
  if (repeated && found.size() > 1) {
    std::string all;
    for (const std::string& w : found) all += (all.empty() ? "" : ", ") + w;
    out.text += " (" + all + "; names must be unique among the <" + type + ">s)";
  }
  if (const int line = mujocoLine(s)) {
    out.where = elementOnLine(files, line, objectName(s));
    return out;
  }
  int n = parseKeyframeSizeError(s).key;
  if (n < 0 && std::sscanf(s.c_str(), "Error: key %d:", &n) != 1) n = -1;
  const XmlFile* file = nullptr;
  if (const XMLElement* key = n >= 0 ? findKeyElement(files, n, &file) : nullptr) {
    out.where = describeNamedElement(file->path, *key);
  } else if (!found.empty()) {
    out.where = repeated ? found.back() : found.front();  // a repeated name: its last use
  }
  return out;
}

KeyframeSizeError parseKeyframeSizeError(const std::string& mujoco_message) {
  KeyframeSizeError e;
  int n = -1;
  char field[16] = "";
  if (std::sscanf(mujoco_message.c_str(), "Error: key %d: invalid %15s size", &n, field) == 2 && n >= 0) {
    e.key = n;
    e.field = field;
  }
  return e;
}

const XMLElement* findKeyElement(const std::vector<std::unique_ptr<XmlFile>>& files, int n, const XmlFile** file) {
  int k = 0;
  for (const auto& f : files) {
    std::vector<const XMLElement*> todo{f->doc->RootElement()};
    while (!todo.empty()) {
      const XMLElement* e = todo.back();
      todo.pop_back();
      std::vector<const XMLElement*> children;
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) children.push_back(c);
      for (auto it = children.rbegin(); it != children.rend(); ++it) todo.push_back(*it);
      if (std::string(e->Name()) == "key" && e->Parent() && std::string(e->Parent()->Value()) == "keyframe" &&
          k++ == n) {
        *file = f.get();
        return e;
      }
    }
  }
  return nullptr;
}

std::string describeKeyframeSize(const mjModel* m, const std::string& where, size_t given, const std::string& field) {
  std::string what;
  const std::vector<std::string> owners = fieldOwners(m, field, &what);
  std::vector<std::string> names;
  for (const std::string& o : owners)
    if (names.empty() || names.back() != o) names.push_back(o);
  std::string s = where + ": " + std::to_string(given) + (given == 1 ? " value" : " values") +
                  "; allowed: " + std::to_string(owners.size()) + " (" + what + ": " +
                  (names.empty() ? std::string("none") : nameList(names)) + ")";
  if (given < owners.size()) {
    std::vector<std::string> missing;
    for (size_t i = given; i < owners.size(); ++i)
      if (missing.empty() || missing.back() != owners[i]) missing.push_back(owners[i]);
    s += "; missing: " + nameList(missing);
  } else {
    s += "; " + std::to_string(given - owners.size()) + " too many";
  }
  return s;
}

}  // namespace vmsim
