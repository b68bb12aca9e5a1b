#include "sim/model/model_file.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "core/config/config_schema.h"
#include "core/io/text_file.h"
#include "sim/model/mjcf_compat.h"
#include "sim/model/xml_document.h"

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

// The main file and every file it includes (recursively), parsed; includes resolve against
// the main file's directory, as MuJoCo resolves them.
class IncludeTree {
 public:
  std::vector<std::unique_ptr<XmlFile>> files;  // [0] = main

  explicit IncludeTree(const std::string& path) : dir_(fs::path(path).parent_path()) {
    files.push_back(std::make_unique<XmlFile>(readXmlFile(path)));
    std::vector<std::string> stack{canonical(path)};
    walk(*files.front(), stack);
  }

 private:
  fs::path dir_;

  static std::string canonical(const std::string& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(fs::path(p), ec);
    return ec ? p : c.string();
  }

  void walk(XmlFile& f, std::vector<std::string>& stack) {
    std::function<void(XMLElement*)> visit = [&](XMLElement* e) {
      for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::string(c->Name()) == "include")
          include(f, *c, stack);
        else
          visit(c);
      }
    };
    visit(f.doc->RootElement());
  }

  void include(XmlFile& from, const XMLElement& e, std::vector<std::string>& stack) {
    const char* file = e.Attribute("file");
    if (!file || !*file)
      throw ConfigError(describeElement(from.path, e) + ": <include> needs a file=\"...\" attribute");
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : dir_ / file;
    const std::string path = p.lexically_normal().string();
    const std::string why = inputFileProblem(path);
    if (!why.empty()) throw ConfigError(describeElement(from.path, e) + ": included file '" + path + "' " + why);
    const std::string key = canonical(path);
    for (const std::string& s : stack) {
      if (s == key)
        throw ConfigError(describeElement(from.path, e) + ": '" + file +
                          "' includes itself (directly or through other includes); remove the <include>");
    }
    files.push_back(std::make_unique<XmlFile>(readXmlFile(path)));
    XmlFile& inc = *files.back();
    if (std::string(inc.doc->RootElement()->Name()) != "mujoco") {
      throw ConfigError(describeElement(inc.path, *inc.doc->RootElement()) +
                        ": an included MJCF file needs the root element <mujoco>");
    }
    stack.push_back(key);
    walk(inc, stack);
    stack.pop_back();
  }
};

// URDF: keep fixed links as bodies (a tool link can be the end effector).
void keepFixedLinks(XmlFile* f) {
  XMLElement* robot = f->doc->RootElement();
  XMLElement* mj = robot->FirstChildElement("mujoco");
  if (!mj) {
    mj = f->doc->NewElement("mujoco");
    robot->InsertFirstChild(mj);
  }
  XMLElement* c = mj->FirstChildElement("compiler");
  if (!c) {
    c = f->doc->NewElement("compiler");
    mj->InsertFirstChild(c);
  }
  if (!c->Attribute("fusestatic")) c->SetAttribute("fusestatic", "false");
  f->changed = true;
}

// MuJoCo's "key N: ..." names no line: add the line of the N-th <key> over the files.
std::string keyframeLocation(const std::string& error, const std::vector<std::unique_ptr<XmlFile>>& files) {
  int n = -1;
  if (std::sscanf(error.c_str(), "Error: key %d:", &n) != 1 || n < 0) return "";
  int k = 0;
  for (const auto& f : files) {
    const XMLElement* found = nullptr;
    std::function<void(const XMLElement*)> visit = [&](const XMLElement* e) {
      for (const XMLElement* c = e->FirstChildElement(); c && !found; c = c->NextSiblingElement()) {
        if (std::string(c->Name()) == "key" && c->Parent() && std::string(c->Parent()->Value()) == "keyframe" &&
            k++ == n)
          found = c;
        visit(c);
      }
    };
    visit(f->doc->RootElement());
    if (found) return " (" + describeElement(f->path, *found) + ")";
  }
  return "";
}

// MuJoCo's virtual file system (2 MB of names: on the heap, not a worker thread's stack).
struct Vfs {
  std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
  Vfs() { mj_defaultVFS(vfs.get()); }
  ~Vfs() { mj_deleteVFS(vfs.get()); }
  Vfs(const Vfs&) = delete;
  Vfs& operator=(const Vfs&) = delete;
  void add(const std::string& name, const std::string& text) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0) {
      throw ConfigError(name +
                        ": cannot hold the rewritten model in memory (MuJoCo's VFS is full or the name is used twice)");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], text.data(), text.size());
  }
};

}  // namespace

const char* toString(ModelFormat f) { return f == ModelFormat::Mjcf ? "mjcf" : "urdf"; }

LoadedModel loadModelFile(const std::string& path) {
  LoadedModel out;
  IncludeTree tree(path);
  XmlFile& main = *tree.files.front();
  const std::string root = main.doc->RootElement()->Name();
  if (root == "robot") {
    out.format = ModelFormat::Urdf;
    keepFixedLinks(&main);
  } else if (root == "mujoco") {
    std::vector<XmlFile*> all;
    for (auto& f : tree.files) all.push_back(f.get());
    rewriteForMujoco222(all, &out.warnings);
  } else {
    throw ConfigError(describeElement(path, *main.doc->RootElement()) + ": not a robot model: the root element is <" +
                      root + ">; vmsim reads MJCF (<mujoco>) and URDF (<robot>)");
  }

  bool changed = false;
  for (const auto& f : tree.files) changed = changed || f->changed;
  std::string error;
  mjModel* m = nullptr;
  if (!changed) {
    m = loadXmlLocked(path, nullptr, &error);  // the file exactly as written
  } else {
    // MuJoCo finds VFS files by their base name, the main file first; assets (meshes,
    // textures) still resolve against the main file's directory on disk.
    Vfs vfs;
    std::set<std::string> names;
    for (const auto& f : tree.files) {
      const std::string base = fs::path(f->path).filename().string();
      if (!names.insert(base).second) {
        throw ConfigError(path + ": two included files are named '" + base +
                          "'; vmsim's rewrite needs distinct file names");
      }
      vfs.add(f.get() == &main ? path : base, f->changed ? writeXml(*f->doc) : f->text);
    }
    m = loadXmlLocked(path, vfs.vfs.get(), &error);
  }
  if (!m) {
    const std::string msg = oneLine(error);
    throw ConfigError(path + ": MuJoCo 2.2.2 cannot load the " + (out.format == ModelFormat::Urdf ? "URDF" : "MJCF") +
                      " model: " + msg + keyframeLocation(msg, tree.files));
  }
  out.model.reset(m);
  return out;
}

}  // namespace vmsim
