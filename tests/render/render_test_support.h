// Shared helpers for render tests: a tiny inline scene, model loading, PNG decoding,
// an independent pinhole projection and colour predicates.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <png.h>
#include <unistd.h>

namespace vmsim::render::testing {

// Floor (grey-blue), blue sky, light, a 2-link arm, a free-floating yellow "vehicle" box
// far from the arm, a mocap `target` with a red sphere, and a fixed camera `side` at
// (0,-2,0.5) looking along +y (x right, z up, fovy 45 deg).
inline const char* kSceneXml = R"(
<mujoco model="render_test_scene">
  <visual><global offwidth="320" offheight="240"/></visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".1 .1 .9" rgb2=".1 .1 .9"
             width="32" height="32"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 .1" rgba=".35 .4 .45 1"/>
    <camera name="side" pos="0 -2 0.5" xyaxes="1 0 0 0 0 1"/>
    <camera name="top" pos="0 0 5" xyaxes="1 0 0 0 1 0"/>
    <body name="link1" pos="0 0 0.1">
      <joint name="shoulder" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" rgba=".2 .6 .9 1"/>
      <body name="link2" pos="0.4 0 0">
        <joint name="elbow" type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.035" rgba=".2 .8 .3 1"/>
        <site name="ee" pos="0.3 0 0" size="0.01"/>
      </body>
    </body>
    <body name="vehicle" pos="-1 1 0.2">
      <freejoint/>
      <geom type="box" size="0.2 0.2 0.2" rgba=".95 .85 .1 1"/>
    </body>
    <body name="target" mocap="true" pos="-0.3 0.3 0.4">
      <geom type="sphere" size="0.08" rgba="1 0 0 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
)";

// Same scene without any target body (the caller's marker is the only red thing).
inline const char* kSceneNoTargetXml = R"(
<mujoco model="render_test_scene_no_target">
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 .1" rgba=".35 .4 .45 1"/>
    <body name="link1" pos="0 0 0.1">
      <joint name="shoulder" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" rgba=".2 .6 .9 1"/>
    </body>
  </worldbody>
</mujoco>
)";

inline mjModel* loadXmlString(const char* xml) {
  char path[] = "/tmp/vmsim_render_test_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0) throw std::runtime_error("mkstemps failed");
  const std::size_t len = std::strlen(xml);
  if (write(fd, xml, len) != static_cast<ssize_t>(len)) throw std::runtime_error("write");
  close(fd);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path, nullptr, error, sizeof(error));
  std::remove(path);
  if (m == nullptr) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  return m;
}

// A fresh empty directory under /tmp.
inline std::string makeTempDir() {
  char dir[] = "/tmp/vmsim_render_test_dir_XXXXXX";
  if (mkdtemp(dir) == nullptr) throw std::runtime_error("mkdtemp failed");
  return dir;
}

inline bool fileExists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

inline std::string runCommand(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) out.append(buffer, n);
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // top-down rows
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() +
           (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
};

// Decodes any PNG to 8-bit RGB with libpng; throws on failure.
inline RgbImage readPngRgb(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    throw std::runtime_error("cannot read png " + path + ": " + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr) == 0) {
    throw std::runtime_error("cannot decode png " + path + ": " + image.message);
  }
  return out;
}

inline bool redDominant(const std::uint8_t* p) { return p[0] > 100 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }

// Pixel (column, row from the top) of world point p for a pinhole camera at `pos` with unit
// `forward`, `up` (right = forward x up) and vertical field of view fovy_deg.
inline Eigen::Vector2d projectPinhole(const Eigen::Vector3d& p, const Eigen::Vector3d& pos,
                                      const Eigen::Vector3d& forward, const Eigen::Vector3d& up, double fovy_deg,
                                      int width, int height) {
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d v = p - pos;
  const double depth = v.dot(forward);
  const double f = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  return {0.5 * width + f * v.dot(right) / depth, 0.5 * height - f * v.dot(up) / depth};
}

// Same for MuJoCo's free-camera parameters (lookat [m], distance [m], azimuth/elevation [deg]),
// derived here from the spherical parametrisation, not from MuJoCo's GL camera.
inline Eigen::Vector2d projectFreeCamera(const Eigen::Vector3d& p, const mjvCamera& cam, double fovy_deg, int width,
                                         int height) {
  const double az = cam.azimuth * M_PI / 180.0;
  const double el = cam.elevation * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  const Eigen::Vector3d lookat(cam.lookat[0], cam.lookat[1], cam.lookat[2]);
  return projectPinhole(p, lookat - cam.distance * forward, forward, up, fovy_deg, width, height);
}

}  // namespace vmsim::render::testing
