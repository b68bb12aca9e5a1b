#include "sim/model/urdf_meshes.h"

#include <cctype>
#include <filesystem>
#include <map>

#include "core/config/config_error.h"
#include "core/io/text_file.h"

namespace vmsim {
namespace fs = std::filesystem;
namespace {

using tinyxml2::XMLElement;

// The most mesh files of one URDF (MuJoCo's in-memory file system holds 2000 files).
constexpr size_t kMaxMeshFiles = 1900;

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// An attribute of the URDF's <mujoco><compiler> ("" when it gives none).
std::string compilerAttribute(const XmlFile& urdf, const char* name) {
  const XMLElement* mj = urdf.doc->RootElement()->FirstChildElement("mujoco");
  const XMLElement* c = mj ? mj->FirstChildElement("compiler") : nullptr;
  const char* d = c ? c->Attribute(name) : nullptr;
  return d ? d : "";
}
std::string meshDir(const XmlFile& urdf) { return compilerAttribute(urdf, "meshdir"); }

// The file types MuJoCo 2.2.2 reads meshes from.
bool readableMesh(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".stl" || ext == ".obj" || ext == ".msh";
}

class MeshResolver {
 public:
  MeshResolver(const XmlFile& urdf, const std::vector<std::string>& package_path)
      : urdf_(urdf), dir_(fs::path(urdf.path).parent_path()), package_path_(package_path) {}

  // Where `filename` may be, in the order vmsim looks.
  std::vector<fs::path> candidates(const XMLElement& mesh, const std::string& filename) const {
    std::vector<fs::path> out;
    if (startsWith(filename, "package://")) {
      packageCandidates(mesh, filename.substr(10), &out);
    } else if (startsWith(filename, "file://")) {
      out.push_back(fs::path(filename.substr(7)));
    } else if (filename.find("://") != std::string::npos) {
      throw ConfigError(describeAttribute(urdf_.path, mesh, "filename") +
                        ": a URL vmsim cannot read; allowed: a path (relative to the URDF's directory), "
                        "file://PATH or package://PACKAGE/PATH (docs/models.md, section 4)");
    } else {
      out.push_back(fs::path(filename).is_absolute() ? fs::path(filename) : dir_ / filename);
    }
    // MuJoCo's own rule: the file's name alone, in the mesh directory.
    const fs::path name = fs::path(filename).filename();
    if (!name.empty()) out.push_back(dir_ / meshDir(urdf_) / name);
    return out;
  }

 private:
  const XmlFile& urdf_;
  fs::path dir_;
  const std::vector<std::string>& package_path_;

  void packageCandidates(const XMLElement& mesh, const std::string& url, std::vector<fs::path>* out) const {
    const size_t slash = url.find('/');
    if (slash == 0 || slash == std::string::npos || slash + 1 == url.size()) {
      throw ConfigError(describeAttribute(urdf_.path, mesh, "filename") +
                        ": not a package URL; allowed: package://PACKAGE/PATH");
    }
    const std::string pkg = url.substr(0, slash), rest = url.substr(slash + 1);
    for (const std::string& d : package_path_) {
      out->push_back(fs::path(d) / pkg / rest);
      if (fs::path(d).lexically_normal().filename() == pkg) out->push_back(fs::path(d) / rest);
    }
    std::error_code ec;
    fs::path a = fs::absolute(dir_, ec).lexically_normal();
    for (; !ec && !a.empty() && a != a.root_path(); a = a.parent_path()) {
      if (a.filename() == pkg) out->push_back(a / rest);
    }
  }
};

std::string list(const std::vector<fs::path>& paths) {
  std::string s;
  for (const fs::path& p : paths) s += (s.empty() ? "" : ", ") + p.lexically_normal().string();
  return s;
}

// The first candidate that is a regular file ("" when none is).
std::string firstFile(const std::vector<fs::path>& candidates) {
  for (const fs::path& p : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
  }
  return "";
}

}  // namespace

std::vector<MeshFile> resolveUrdfMeshes(XmlFile* urdf, const std::vector<std::string>& package_path) {
  const MeshResolver resolver(*urdf, package_path);
  std::vector<MeshFile> out;
  std::map<std::string, size_t> by_path;  // resolved path -> index in out
  std::vector<XMLElement*> meshes;
  // MuJoCo drops <visual> geoms (and never reads their meshes) unless discardvisual="false".
  const bool visual = compilerAttribute(*urdf, "discardvisual") == "false";
  for (XMLElement* link = urdf->doc->RootElement()->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    for (XMLElement* part = link->FirstChildElement(); part; part = part->NextSiblingElement()) {
      if (std::string(part->Name()) == "visual" && !visual) continue;
      XMLElement* g = part->FirstChildElement("geometry");
      for (XMLElement* m = g ? g->FirstChildElement("mesh") : nullptr; m; m = m->NextSiblingElement("mesh"))
        meshes.push_back(m);
    }
  }
  for (XMLElement* m : meshes) {
    const char* name = m->Attribute("filename");
    if (!name) continue;  // MuJoCo names the missing attribute with its line
    const std::vector<fs::path> where = resolver.candidates(*m, name);
    const std::string path = firstFile(where);
    std::error_code ec;
    if (path.empty() && fs::exists(where.front(), ec) && !fs::is_regular_file(where.front(), ec)) {
      throw ConfigError(describeAttribute(urdf->path, *m, "filename") + ": '" + where.front().string() + "' " +
                        inputFileProblem(where.front().string()) + "; allowed: a mesh file (.stl, .obj, .msh)");
    }
    if (path.empty()) {
      throw ConfigError(describeAttribute(urdf->path, *m, "filename") + ": not found; vmsim looked in: " + list(where) +
                        " (docs/models.md, section 4: mesh paths and model.package_path)");
    }
    if (!readableMesh(path)) {
      throw ConfigError(describeAttribute(urdf->path, *m, "filename") + ": '" + path +
                        "' is not a mesh file MuJoCo 2.2.2 reads; allowed: .stl, .obj or .msh (convert it, e.g. to "
                        "STL)");
    }
    auto it = by_path.find(path);
    if (it == by_path.end()) {
      if (out.size() >= kMaxMeshFiles) {
        throw ConfigError(describeAttribute(urdf->path, *m, "filename") + ": more than " +
                          std::to_string(kMaxMeshFiles) + " mesh files; vmsim reads at most " +
                          std::to_string(kMaxMeshFiles));
      }
      MeshFile f;
      f.vfs_name = "vmsim_mesh_" + std::to_string(out.size() + 1) + "_" + fs::path(path).filename().string();
      f.path = path;
      const std::string why = inputFileProblem(path);
      if (!why.empty() || !readTextFile(path, &f.bytes)) {
        throw ConfigError(describeAttribute(urdf->path, *m, "filename") + ": the mesh file '" + path + "' " +
                          (why.empty() ? "cannot be read" : why) + "; " + kInputFileRule);
      }
      it = by_path.emplace(path, out.size()).first;
      out.push_back(std::move(f));
    }
    m->SetAttribute("filename", out[it->second].vfs_name.c_str());
    urdf->changed = true;
  }
  return out;
}

}  // namespace vmsim
