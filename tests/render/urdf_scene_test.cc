// URDF scenes: <material> colours reach the compiled model's geoms, and a render adds a floor
// to the picture only (the physics model, its contacts and the run's log are those of a run
// without rendering). The overlay modes: compact text stays in the bottom-left corner, none
// draws no text.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config.h"
#include "render/render_observer.h"
#include "sim/experiment.h"
#include "sim/model/model_file.h"
#include "sim/plant.h"
#include "tests/render/capture_sink.h"
#include "tests/render/render_test_support.h"
#include "tests/repo_path.h"

namespace vmsim::render {
namespace {

namespace fs = std::filesystem;
using vmsim::testing::repoPath;

// Two coloured links as ROS writes them: a robot-level named material used by a <visual>
// written after the link's <collision>, and a link with two inline-coloured visuals and two
// collisions (MuJoCo 2.2.2 gives the first link grey and every geom of the second the last colour).
const char* kColouredUrdf = R"(<?xml version="1.0"?>
<robot name="coloured">%MUJOCO%
  <material name="blue"><color rgba="0.1 0.2 0.9 1"/></material>
  <link name="base_link">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision>
    <visual><geometry><cylinder radius="0.1" length="0.1"/></geometry><material name="blue"/></visual>
  </link>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.2"/><geometry><box size="0.05 0.05 0.4"/></geometry><material name="green"><color rgba="0.1 0.8 0.2 1"/></material></visual>
    <visual><origin xyz="0 0 0.45"/><geometry><sphere radius="0.05"/></geometry><material name="red"><color rgba="0.9 0.1 0.1 1"/></material></visual>
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.05 0.05 0.4"/></geometry></collision>
    <collision><origin xyz="0 0 0.45"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="j" type="revolute"><parent link="base_link"/><child link="arm"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)";

std::string writeUrdf(const std::string& dir, const std::string& mujoco) {
  std::string text = kColouredUrdf;
  text.replace(text.find("%MUJOCO%"), 8, mujoco);
  const std::string path = dir + "/coloured.urdf";
  std::ofstream(path) << text;
  return path;
}

std::vector<std::vector<float>> bodyRgba(const mjModel* m, const char* body) {
  const int b = mj_name2id(m, mjOBJ_BODY, body);
  std::vector<std::vector<float>> out;
  if (b < 0) return out;
  for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
    out.emplace_back(m->geom_rgba + 4 * g, m->geom_rgba + 4 * g + 4);
  }
  return out;
}

using Rgba = std::vector<float>;
const Rgba kBlue = {0.1f, 0.2f, 0.9f, 1.0f}, kGreen = {0.1f, 0.8f, 0.2f, 1.0f}, kRed = {0.9f, 0.1f, 0.1f, 1.0f};

TEST(UrdfColors, MaterialsReachTheCollisionGeoms) {
  const std::string dir = testing::makeTempDir();
  const LoadedModel loaded = loadModelFile(writeUrdf(dir, ""));
  const mjModel* m = loaded.model.get();
  EXPECT_EQ(bodyRgba(m, "base_link"), (std::vector<Rgba>{kBlue}));
  EXPECT_EQ(bodyRgba(m, "arm"), (std::vector<Rgba>{kGreen, kRed}));
  fs::remove_all(dir);
}

TEST(UrdfColors, KeptVisualGeomsGetTheirOwnColour) {
  const std::string dir = testing::makeTempDir();
  const LoadedModel loaded = loadModelFile(writeUrdf(dir, "<mujoco><compiler discardvisual=\"false\"/></mujoco>"));
  const mjModel* m = loaded.model.get();
  // file order: base_link collision, visual; arm visual, visual, collision, collision
  EXPECT_EQ(bodyRgba(m, "base_link"), (std::vector<Rgba>{kBlue, kBlue}));
  EXPECT_EQ(bodyRgba(m, "arm"), (std::vector<Rgba>{kGreen, kRed, kGreen, kRed}));
  fs::remove_all(dir);
}

TEST(UrdfColors, TheShippedUrdfArmIsColoured) {
  const LoadedModel loaded = loadModelFile(repoPath("mjcf/arm3.urdf"));
  const mjModel* m = loaded.model.get();
  ASSERT_GE(m->ngeom, 5);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0) << "visual shapes only: nothing collides";
    EXPECT_FALSE(m->geom_rgba[4 * g] == 0.5f && m->geom_rgba[4 * g + 1] == 0.5f && m->geom_rgba[4 * g + 2] == 0.5f)
        << "geom " << g << " is MuJoCo's default grey";
  }
}

using testing::CaptureSink;

// The model's geom count and the contacts at every tick.
class PhysicsProbe : public RunObserver {
 public:
  void onStart(const Plant& plant, const Config&) override { ngeom = plant.model()->ngeom; }
  void onTick(const Plant& plant, const TickRecord&) override { contacts.push_back(plant.data()->ncon); }
  int ngeom = -1;
  std::vector<int> contacts;
};

struct Rendered {
  std::vector<std::vector<std::uint8_t>> frames;
  int ngeom = -1;
  std::vector<int> contacts;
  std::string log;
  bool floor = false;
};

// Runs `config` into `out` with (render = true) or without a RenderObserver.
Rendered runConfig(const std::string& config_rel, const std::vector<std::string>& sets, bool render,
                   OverlayMode overlay, const std::string& out) {
  const Config config = loadConfigFile(repoPath(config_rel), sets);
  RenderSettings rs;
  rs.width = 480;
  rs.height = 360;
  rs.fps = 10;
  rs.shadows = false;
  rs.reflections = false;
  rs.overlay = overlay;
  CaptureSink sink(rs.width, rs.height);
  RenderObserver observer(&sink, rs);
  PhysicsProbe probe;
  RunOptions options;
  options.out_dir = out;
  options.observers = {&probe};
  if (render) options.observers.push_back(&observer);
  EXPECT_EQ(runExperiment(config, options).status, RunStatus::Ok);
  Rendered r;
  r.frames = std::move(sink.frames);
  r.ngeom = probe.ngeom;
  r.contacts = probe.contacts;
  r.log = testing::runCommand("cat " + out + "/log.csv");
  r.floor = render && observer.renderer() != nullptr && observer.renderer()->scene().ngeom > 0 &&
            std::any_of(observer.renderer()->scene().geoms,
                        observer.renderer()->scene().geoms + observer.renderer()->scene().ngeom,
                        [](const mjvGeom& g) { return g.type == mjGEOM_PLANE && g.category == mjCAT_DECOR; });
  return r;
}

TEST(RenderFloor, IsInThePictureOnlyNeverInThePhysicsOrTheLog) {
  const std::string dir = testing::makeTempDir();
  const std::vector<std::string> sets = {"sim.duration=0.5"};
  // The rendered run first: in the sanitizer build, a plain run before the first render (the
  // OSMesa library opened after the log writer's thread came and went) makes LeakSanitizer's
  // exit-time scan crash on a bogus dynamic-TLS range of the main thread (a libsanitizer
  // fault, not a leak: the test passes, the process then dies in the tracer).
  const Rendered drawn = runConfig("configs/urdf_arm.yaml", sets, true, OverlayMode::kFull, dir + "/render");
  const Rendered plain = runConfig("configs/urdf_arm.yaml", sets, false, OverlayMode::kFull, dir + "/run");
  EXPECT_TRUE(drawn.floor);
  EXPECT_EQ(plain.ngeom, drawn.ngeom);
  EXPECT_EQ(plain.contacts, drawn.contacts);
  EXPECT_FALSE(plain.log.empty());
  EXPECT_EQ(plain.log, drawn.log);
  ASSERT_FALSE(drawn.frames.empty());
  // The bottom rows show the floor (light grey), not the sky gradient (blue over red).
  const testing::RgbImage img{480, 360, drawn.frames.front()};
  const std::uint8_t* p = img.at(240, 350);
  EXPECT_LT(std::abs(int(p[0]) - int(p[2])), 40) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
  // A model with a floor of its own gets none.
  const Rendered arm6 =
      runConfig("configs/arm6_dynamic.yaml", {"sim.duration=0.2"}, true, OverlayMode::kFull, dir + "/arm6");
  EXPECT_FALSE(arm6.floor);
  fs::remove_all(dir);
}

// The box of the pixels where two frames differ; empty (x0 > x1) when they are the same.
struct PixelBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
PixelBox differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int w) {
  PixelBox box;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(int(a[i]) - int(b[i])) < 24) continue;
    const int px = static_cast<int>(i / 3);
    box.x0 = std::min(box.x0, px % w);
    box.x1 = std::max(box.x1, px % w);
    box.y0 = std::min(box.y0, px / w);
    box.y1 = std::max(box.y1, px / w);
  }
  return box;
}

TEST(RenderOverlay, CompactStaysInTheBottomLeftCornerAndNoneDrawsNoText) {
  const std::string dir = testing::makeTempDir();
  const std::vector<std::string> sets = {"sim.duration=0.3"};
  const auto frames = [&](OverlayMode mode) {
    return runConfig("configs/arm6_dynamic.yaml", sets, true, mode, dir + "/" + toString(mode)).frames;
  };
  const auto none = frames(OverlayMode::kNone), compact = frames(OverlayMode::kCompact),
             full = frames(OverlayMode::kFull);
  ASSERT_EQ(none.size(), 3u);
  ASSERT_EQ(compact.size(), none.size());
  ASSERT_EQ(full.size(), none.size());
  for (std::size_t f = 0; f < none.size(); ++f) {
    const PixelBox c = differing(none[f], compact[f], 480);
    ASSERT_GE(c.x1, 0) << "compact draws text";
    EXPECT_GE(c.y0, 360 * 90 / 100) << "compact text in the bottom 10% of the frame";
    EXPECT_LE(c.x1, 480 / 2) << "and in its left half";
    const PixelBox u = differing(none[f], full[f], 480);
    ASSERT_GE(u.x1, 0) << "full draws text";
    EXPECT_LE(u.y0, 10) << "full text from the top";
    EXPECT_GT(u.y1, 360 / 4) << "full text covers more than a quarter of the height";
  }
  fs::remove_all(dir);
}

TEST(RenderOverlay, ParsesTheThreeModesAndNamesThemForABadOne) {
  EXPECT_EQ(parseOverlayMode("full"), OverlayMode::kFull);
  EXPECT_EQ(parseOverlayMode("compact"), OverlayMode::kCompact);
  EXPECT_EQ(parseOverlayMode("none"), OverlayMode::kNone);
  try {
    parseOverlayMode("small");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'small'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("full, compact, none"), std::string::npos) << e.what();
  }
  EXPECT_EQ(compactFontScale(360), mjFONTSCALE_50);
  EXPECT_EQ(compactFontScale(1080), mjFONTSCALE_150);
}

}  // namespace
}  // namespace vmsim::render
