// Where a URDF's mesh files are. MuJoCo 2.2.2's URDF reader keeps only a mesh file's name
// (meshes/collision/base.stl is looked for as <the URDF's directory>/base.stl) and cannot read
// package:// URLs, so vmsim resolves every <mesh filename="..."> itself, in this order:
//   - package://PKG/REST: DIR/PKG/REST for each DIR of the package path (model.package_path,
//     in order; DIR/REST where DIR itself is named PKG), then A/REST for each ancestor
//     directory A of the URDF that is named PKG, nearest first;
//   - file://PATH: PATH; any other URL (http://...) is refused;
//   - a relative path: against the URDF's directory; an absolute path: as it is;
//   - then MuJoCo's own rule (the file's name alone, in the URDF's directory, or in the
//     directory of the URDF's <mujoco><compiler meshdir>), so that files that loaded before
//     still load.
// The first regular file found is read into memory under a name of its own (two meshes named
// base.stl in different directories stay two meshes), and the <mesh> is renamed to it. It must
// be a file type MuJoCo 2.2.2 reads (.stl, .obj, .msh). <visual> meshes are left alone unless
// the URDF sets <mujoco><compiler discardvisual="false"/>: MuJoCo drops visual geoms.
#pragma once

#include <string>
#include <vector>

#include "sim/model/xml_document.h"

namespace vmsim {

// A mesh file read for MuJoCo's in-memory file system.
struct MeshFile {
  std::string vfs_name;  // the name the rewritten <mesh filename> gives
  std::string path;      // where it was found
  std::string bytes;
};

// Resolves and reads every <mesh filename> of `urdf` (sets urdf->changed when there is one).
// Throws ConfigError "<urdf>:<line>: <mesh>: attribute 'filename' = '...': not found; vmsim
// looked in: ..." for a mesh found nowhere, and for a file it cannot read.
std::vector<MeshFile> resolveUrdfMeshes(XmlFile* urdf, const std::vector<std::string>& package_path);

}  // namespace vmsim
