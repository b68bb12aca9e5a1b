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

std::string objectNames(const mjModel* m, mjtObj type) {
  int n = 0;
  switch (type) {
    case mjOBJ_SITE: n = m->nsite; break;
    case mjOBJ_JOINT: n = m->njnt; break;
    case mjOBJ_BODY: n = m->nbody; break;
    case mjOBJ_CAMERA: n = m->ncam; break;
    case mjOBJ_ACTUATOR: n = m->nu; break;
    case mjOBJ_KEY: n = m->nkey; break;
    default: return "";
  }
  std::string out;
  for (int i = 0; i < n; ++i) {
    const char* s = mj_id2name(m, type, i);
    if (s && *s) out += (out.empty() ? "" : ", ") + std::string(s);
  }
  return out.empty() ? "(none)" : out;
}

std::string objectNamesNear(const mjModel* m, mjtObj type, const std::string& wanted) {
  std::vector<std::string> names;
  int n = 0;
  switch (type) {
    case mjOBJ_SITE: n = m->nsite; break;
    case mjOBJ_JOINT: n = m->njnt; break;
    case mjOBJ_BODY: n = m->nbody; break;
    case mjOBJ_CAMERA: n = m->ncam; break;
    case mjOBJ_ACTUATOR: n = m->nu; break;
    case mjOBJ_KEY: n = m->nkey; break;
    default: break;
  }
  for (int i = 0; i < n; ++i) {
    const char* s = mj_id2name(m, type, i);
    if (s && *s) names.emplace_back(s);
  }
  const std::string near = nearestWord(wanted, names);
  return objectNames(m, type) + (near.empty() ? "" : " (did you mean '" + clipForMessage(near) + "'?)");
}

std::string mujocoVersion() {
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string((v / 10) % 10) + "." + std::to_string(v % 10);
}

}  // namespace vmsim
