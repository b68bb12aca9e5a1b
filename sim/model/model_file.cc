#include "sim/model/model_file.h"

#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

#include "core/config/config_schema.h"
#include "sim/model/include_tree.h"
#include "sim/model/load_error.h"
#include "sim/model/mjcf_compat.h"
#include "sim/model/model_numbers.h"
#include "sim/model/urdf_check.h"
#include "sim/model/urdf_colors.h"
#include "sim/model/urdf_meshes.h"

namespace vmsim {
namespace fs = std::filesystem;
namespace {

using tinyxml2::XMLElement;
using Files = std::vector<std::unique_ptr<XmlFile>>;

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

// Compiles the files as they are now (rewritten ones from memory); nullptr and *error on failure.
mjModel* compile(const std::string& path, const Files& files, const std::vector<MeshFile>& meshes, std::string* error) {
  bool changed = !meshes.empty();
  for (const auto& f : files) changed = changed || f->changed;
  if (!changed) return loadXmlLocked(path, nullptr, error);  // the file exactly as written
  // MuJoCo finds VFS files by their base name, the main file first; other assets (MJCF
  // meshes, textures) still resolve against the main file's directory on disk.
  Vfs vfs;
  std::set<std::string> names;
  for (const auto& f : files) {
    const std::string base = fs::path(f->path).filename().string();
    if (!names.insert(base).second) {
      throw ConfigError(path + ": two included files are named '" + base +
                        "'; vmsim's rewrite needs distinct file names");
    }
    vfs.add(f.get() == files.front().get() ? path : base, f->changed ? writeXml(*f->doc) : f->text);
  }
  for (const MeshFile& m : meshes) vfs.add(m.vfs_name, m.bytes);
  return loadXmlLocked(path, vfs.vfs.get(), error);
}

// Removes every <keyframe> (to compile the model once more and say what a keyframe lacks).
void dropKeyframes(Files* files) {
  for (auto& f : *files) {
    XMLElement* root = f->doc->RootElement();
    for (XMLElement* k = root->FirstChildElement("keyframe"); k; k = root->FirstChildElement("keyframe")) {
      root->DeleteChild(k);
      f->changed = true;
    }
  }
}

// The ConfigError for MuJoCo's `error`: its message with the user's file and line.
[[noreturn]] void refuse(const std::string& path, ModelFormat format, const std::string& error, Files* files,
                         const std::vector<MeshFile>& meshes) {
  const ExplainedLoadError explained = explainLoadError(error, *files, meshes);
  const std::string& msg = explained.text;
  const std::string head = (explained.where.empty() ? path : explained.where) + ": MuJoCo 2.2.2 cannot load the " +
                           (format == ModelFormat::Urdf ? "URDF" : "MJCF") + " model: ";
  const KeyframeSizeError k = parseKeyframeSizeError(msg);
  const XmlFile* file = nullptr;
  const XMLElement* key = k.key >= 0 ? findKeyElement(*files, k.key, &file) : nullptr;
  if (key) {
    const std::string where = describeAttribute(file->path, *key, k.field.c_str());  // before the keyframes go
    std::vector<double> given;
    readNumbers(key->Attribute(k.field.c_str()), &given);
    dropKeyframes(files);
    std::string again;
    const ModelPtr without(compile(path, *files, meshes, &again));
    if (without) throw ConfigError(describeKeyframeSize(without.get(), where, given.size(), k.field));
  }
  throw ConfigError(head + msg);
}

}  // namespace

const char* toString(ModelFormat f) { return f == ModelFormat::Mjcf ? "mjcf" : "urdf"; }

LoadedModel loadModelFile(const std::string& path, const ModelFileOptions& options) {
  LoadedModel out;
  IncludeTree tree(path);
  XmlFile& main = *tree.files.front();
  const std::string root = main.doc->RootElement()->Name();
  std::vector<MeshFile> meshes;
  if (root == "robot") {
    out.format = ModelFormat::Urdf;
    checkUrdf(main);
    checkFiniteNumbers(main);
    meshes = resolveUrdfMeshes(&main, options.package_path);
    keepFixedLinks(&main);
  } else if (root == "mujoco") {
    std::vector<XmlFile*> all;
    for (auto& f : tree.files) {
      checkFiniteNumbers(*f);
      all.push_back(f.get());
    }
    rewriteForMujoco222(all, &out.warnings);
  } else {
    throw ConfigError(describeElement(path, *main.doc->RootElement()) + ": not a robot model: the root element is <" +
                      root + ">; vmsim reads MJCF (<mujoco>) and URDF (<robot>)");
  }
  std::string error;
  mjModel* m = compile(path, tree.files, meshes, &error);
  if (!m) refuse(path, out.format, error, &tree.files, meshes);
  if (out.format == ModelFormat::Urdf) applyUrdfColors(main, m);
  out.model.reset(m);
  return out;
}

}  // namespace vmsim
