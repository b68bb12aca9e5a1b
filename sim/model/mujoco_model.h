// Owning handles for mjModel / mjData, MJCF loading with clear errors, and MuJoCo's error
// and warning hooks routed to C++ (errors throw, warnings go to stderr, not MUJOCO_LOG.TXT).
#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace vmsim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Installs the error/warning hooks once per process (thread-safe).
void installMujocoHooks();

// MuJoCo's version as "major.minor.patch", from mj_version() of the library in use (222 -> "2.2.2").
std::string mujocoVersion();

// Loads an MJCF file; throws std::runtime_error("<path>: <MuJoCo's message>").
ModelPtr loadMjcfFile(const std::string& path);

// Loads MJCF text through MuJoCo's virtual file system; `name` appears in errors.
ModelPtr loadMjcfString(const std::string& xml, const std::string& name);

// mj_loadXML(filename, vfs) under the process-wide load lock; nullptr and *error on failure.
mjModel* loadXmlLocked(const std::string& filename, const mjVFS* vfs, std::string* error);

// The names of all objects of a type (mjOBJ_SITE, ...), comma-separated, for error messages.
std::string objectNames(const mjModel* m, mjtObj type);

// objectNames, then " (did you mean 'NAME'?)" with the name nearest to `wanted` when one is
// near (nearestWord, core/config/config_schema.h), for "'x' not found" messages.
std::string objectNamesNear(const mjModel* m, mjtObj type, const std::string& wanted);

}  // namespace vmsim
