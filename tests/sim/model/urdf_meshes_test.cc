// URDF mesh paths as ROS packages write them: relative to the URDF (meshes/collision/...),
// package://PKG/... found on model.package_path or as an ancestor directory named PKG. MuJoCo
// 2.2.2's URDF reader kept only the file's name: "meshes/collision/base.stl" failed as
// "could not open STL file 'ur/base.stl'", and two meshes named base.stl were one.
#include "sim/model/urdf_meshes.h"

#include <cstdint>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/config/config_schema.h"
#include "sim/model/model_file.h"
#include "tests/sim/model/model_test_support.h"

namespace vmsim::urdf_meshes_test {
namespace {

namespace fs = std::filesystem;

// A binary STL of a box of half-size h [m] (12 triangles).
void writeStlBox(const fs::path& path, float h) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  const char header[80] = "vmsim test box";
  out.write(header, 80);
  const std::uint32_t n = 12;
  out.write(reinterpret_cast<const char*>(&n), 4);
  const float v[8][3] = {{-h, -h, -h}, {-h, -h, h}, {-h, h, -h}, {-h, h, h},
                         {h, -h, -h},  {h, -h, h},  {h, h, -h},  {h, h, h}};
  const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                            {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (int k : f) out.write(reinterpret_cast<const char*>(v[k]), 12);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

// A ROS-style two-link URDF whose collision geometry is the two meshes given.
std::string meshUrdf(const std::string& base_mesh, const std::string& arm_mesh) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"ur\">\n  <link name=\"base_link\">\n    <collision>\n"
         "      <geometry><mesh filename=\"" +
         base_mesh +
         "\"/></geometry>\n    </collision>\n  </link>\n  <link name=\"arm_link\">\n"
         "    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
         "izz=\"0.01\"/></inertial>\n    <collision>\n      <geometry><mesh filename=\"" +
         arm_mesh +
         "\"/></geometry>\n    </collision>\n  </link>\n  <joint name=\"shoulder\" type=\"revolute\">\n"
         "    <parent link=\"base_link\"/>\n    <child link=\"arm_link\"/>\n    <axis xyz=\"0 0 1\"/>\n"
         "    <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/>\n  </joint>\n</robot>\n";
}

// The largest distance of a vertex of mesh i from its centre [m] (MuJoCo centres a mesh and
// turns it to its inertia frame): a box of half-size h gives sqrt(3) h.
double meshExtent(const mjModel* m, int i) {
  double e = 0;
  for (int v = m->mesh_vertadr[i]; v < m->mesh_vertadr[i] + m->mesh_vertnum[i]; ++v) {
    const float* p = m->mesh_vert + 3 * v;
    e = std::max(e, std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]));
  }
  return e / std::sqrt(3.0);
}

// A fresh directory of this test.
fs::path testDir() {
  const fs::path d = fs::path(testing::writeModelFile("unused", "")).parent_path();
  fs::remove(d / "unused");
  return d;
}

std::string loadError(const std::string& path, const ModelFileOptions& o = {}) {
  try {
    loadModelFile(path, o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfMeshes, RelativeMeshPathsResolveAgainstTheUrdfDirectory) {
  const fs::path ur = testDir() / "ur";
  writeStlBox(ur / "meshes/collision/base.stl", 0.05f);
  writeStlBox(ur / "meshes/visual/base.stl", 0.1f);
  fs::create_directories(ur / "urdf");
  std::ofstream(ur / "urdf/arm.urdf") << meshUrdf("../meshes/collision/base.stl", "../meshes/visual/base.stl");
  const LoadedModel lm = loadModelFile((ur / "urdf/arm.urdf").string());
  ASSERT_EQ(lm.model->nmesh, 2) << "two files named base.stl are two meshes";
  EXPECT_NEAR(meshExtent(lm.model.get(), 0), 0.05, 1e-6);
  EXPECT_NEAR(meshExtent(lm.model.get(), 1), 0.1, 1e-6);
}

TEST(UrdfMeshes, PackageUrlsResolveOnThePackagePathThenTheUrdfsAncestors) {
  const fs::path d = testDir();
  // The URDF inside its package: the ancestor directory named ur_description.
  writeStlBox(d / "ur_description/meshes/collision/base.stl", 0.05f);
  writeStlBox(d / "ur_description/meshes/collision/shoulder.stl", 0.07f);
  fs::create_directories(d / "ur_description/urdf");
  const std::string inside = (d / "ur_description/urdf/ur.urdf").string();
  std::ofstream(inside) << meshUrdf("package://ur_description/meshes/collision/base.stl",
                                    "package://ur_description/meshes/collision/shoulder.stl");
  const LoadedModel lm = loadModelFile(inside);
  ASSERT_EQ(lm.model->nmesh, 2);
  EXPECT_NEAR(meshExtent(lm.model.get(), 1), 0.07, 1e-6);
  // A URDF outside the package: found on the package path only.
  fs::create_directories(d / "robots");
  const std::string outside = (d / "robots/ur.urdf").string();
  std::ofstream(outside) << meshUrdf("package://ur_description/meshes/collision/base.stl",
                                     "package://ur_description/meshes/collision/shoulder.stl");
  const std::string e = loadError(outside);
  EXPECT_NE(e.find(outside + ":5: <mesh>: attribute 'filename' = 'package://ur_description/meshes/collision/base.stl': "
                             "not found; vmsim looked in: "),
            std::string::npos)
      << e;
  ModelFileOptions o;
  o.package_path = {(d / "nowhere").string(), d.string()};
  EXPECT_EQ(loadModelFile(outside, o).model->nmesh, 2);
  o.package_path = {(d / "ur_description").string()};  // the package directory itself
  EXPECT_EQ(loadModelFile(outside, o).model->nmesh, 2);
}

TEST(UrdfMeshes, AMeshFoundNowhereNamesTheUrdfLineAndWhereVmsimLooked) {
  const fs::path d = testDir();
  writeStlBox(d / "meshes/base.stl", 0.05f);
  const std::string path = (d / "arm.urdf").string();
  std::ofstream(path) << meshUrdf("meshes/base.stl", "meshes/forearm.stl");
  EXPECT_EQ(loadError(path),
            path + ":11: <mesh>: attribute 'filename' = 'meshes/forearm.stl': not found; vmsim looked in: " +
                (d / "meshes/forearm.stl").string() + ", " + (d / "forearm.stl").string() +
                " (docs/models.md, section 4: mesh paths and model.package_path)");
}

TEST(UrdfMeshes, UnreadableMeshTypesAndUrlsAreRefused) {
  const fs::path d = testDir();
  writeStlBox(d / "meshes/base.stl", 0.05f);
  writeStlBox(d / "meshes/arm.dae", 0.05f);
  const std::string path = (d / "arm.urdf").string();
  std::ofstream(path) << meshUrdf("meshes/base.stl", "meshes/arm.dae");
  EXPECT_NE(
      loadError(path).find(":11: <mesh>: attribute 'filename' = 'meshes/arm.dae': '" + (d / "meshes/arm.dae").string() +
                           "' is not a mesh file MuJoCo 2.2.2 reads; allowed: .stl, .obj or .msh"),
      std::string::npos)
      << loadError(path);
  std::ofstream(path) << meshUrdf("meshes/base.stl", "https://example.org/arm.stl");
  EXPECT_NE(loadError(path).find(":11: <mesh>: attribute 'filename' = 'https://example.org/arm.stl': a URL vmsim "
                                 "cannot read"),
            std::string::npos)
      << loadError(path);
}

// MuJoCo drops <visual> geoms of a URDF: their meshes (often .dae) are not read, unless the
// URDF keeps them (discardvisual="false").
TEST(UrdfMeshes, VisualMeshesAreReadOnlyWhenMujocoKeepsThem) {
  const fs::path d = testDir();
  writeStlBox(d / "meshes/base.stl", 0.05f);
  writeStlBox(d / "meshes/arm.stl", 0.05f);
  std::string text = meshUrdf("meshes/base.stl", "meshes/arm.stl");
  text.replace(text.find("  </link>\n  <link name=\"arm_link\">"), 0,
               "    <visual><geometry><mesh filename=\"package://ur_description/meshes/visual/base.dae\"/></geometry>"
               "</visual>\n");
  const std::string path = (d / "arm.urdf").string();
  std::ofstream(path) << text;
  EXPECT_EQ(loadModelFile(path).model->nmesh, 2);
  text.replace(text.find("<robot name=\"ur\">") + 17, 0, "\n  <mujoco><compiler discardvisual=\"false\"/></mujoco>");
  std::ofstream(path) << text;
  EXPECT_NE(loadError(path).find("package://ur_description/meshes/visual/base.dae': not found"), std::string::npos)
      << loadError(path);
}

}  // namespace
}  // namespace vmsim::urdf_meshes_test
