#include "sim/model/mujoco_model.h"

#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "core/config/config_schema.h"

namespace vmsim {
namespace {

void throwingErrorHandler(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
void stderrWarningHandler(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

// mj_loadXML keeps the last parsed model in a process-wide global (mj_saveLastXML), freed and
// replaced on every load: concurrent loads (sweep worker threads) must be serialized.
std::mutex& xmlLoadMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void installMujocoHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwingErrorHandler;
    mju_user_warning = stderrWarningHandler;
  });
}

mjModel* loadXmlLocked(const std::string& filename, const mjVFS* vfs, std::string* error) {
  installMujocoHooks();
  char buffer[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(xmlLoadMutex());
    m = mj_loadXML(filename.c_str(), vfs, buffer, sizeof(buffer));
  }
  if (!m && error) *error = buffer;
  return m;
}

ModelPtr loadMjcfFile(const std::string& path) {
  installMujocoHooks();
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(xmlLoadMutex());
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  }
  if (!m) throw std::runtime_error(path + ": cannot load MJCF: " + error);
  return ModelPtr(m);
}

ModelPtr loadMjcfString(const std::string& xml, const std::string& name) {
  installMujocoHooks();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = "vmsim_generated.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error(name + ": cannot create the in-memory MJCF file");
  }
  const int i = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(xmlLoadMutex());
    m = mj_loadXML(file.c_str(), vfs.get(), error, sizeof(error));
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(name + ": cannot load MJCF: " + error);
  return ModelPtr(m);
}

namespace {

// The number of objects of `type` in m; -1 for a type the name lists do not cover.
int objectCount(const mjModel* m, mjtObj type) {
  switch (type) {
    case mjOBJ_SITE: return m->nsite;
    case mjOBJ_JOINT: return m->njnt;
    case mjOBJ_BODY: return m->nbody;
    case mjOBJ_CAMERA: return m->ncam;
    case mjOBJ_ACTUATOR: return m->nu;
    case mjOBJ_KEY: return m->nkey;
    default: return -1;
  }
}

// The non-empty names of the objects of `type`, in id order.
std::vector<std::string> namesOf(const mjModel* m, mjtObj type) {
  std::vector<std::string> names;
  for (int i = 0; i < objectCount(m, type); ++i) {
    const char* s = mj_id2name(m, type, i);
    if (s && *s) names.emplace_back(s);
  }
  return names;
}

}  // namespace

std::string objectNames(const mjModel* m, mjtObj type) {
  if (objectCount(m, type) < 0) return "";
  std::string out;
  for (const std::string& s : namesOf(m, type)) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "(none)" : out;
}

std::string objectNamesNear(const mjModel* m, mjtObj type, const std::string& wanted) {
  const std::string near = nearestWord(wanted, namesOf(m, type));
  return objectNames(m, type) + (near.empty() ? "" : " (did you mean '" + clipForMessage(near) + "'?)");
}

std::string mujocoVersion() {
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string((v / 10) % 10) + "." + std::to_string(v % 10);
}

}  // namespace vmsim
