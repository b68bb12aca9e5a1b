// Render throughput: bare mjr_render + mjr_readPixels vs SceneRenderer (decorations, flip)
// vs SceneRenderer + VideoSink (H.264 through ffmpeg on a writer thread).
// Usage: vmsim_render_bench [--frames N] [--reps R] [--model file.xml] [--out dir]
// Prints the best of R interleaved repetitions per figure (robust to other load).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/osmesa_context.h"
#include "render/scene_renderer.h"
#include "render/video_sink.h"

namespace {

using vmsim::render::OsmesaContext;
using vmsim::render::SceneOptions;
using vmsim::render::SceneRenderer;
using vmsim::render::VideoSink;

// A 4-joint arm on a floor with a mocap target: roughly the project's typical scene.
const char* kInlineModel = R"(
<mujoco model="bench_arm">
  <visual><quality shadowsize="2048"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".25 .3 .35" rgb2=".35 .4 .45"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.15"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".5 .65 .85" rgb2="0 0 0"
             width="256" height="256"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true" castshadow="true"/>
    <geom name="floor" type="plane" size="3 3 .1" material="grid"/>
    <body name="base" pos="0 0 0.05">
      <geom type="cylinder" size=".12 .05" rgba=".3 .3 .35 1"/>
      <body name="l1" pos="0 0 0.05">
        <joint name="j1" type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0 0 .4" size=".04" rgba=".8 .6 .2 1"/>
        <body name="l2" pos="0 0 .4">
          <joint name="j2" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 .35 0 0" size=".035" rgba=".2 .5 .8 1"/>
          <body name="l3" pos=".35 0 0">
            <joint name="j3" type="hinge" axis="0 1 0"/>
            <geom type="capsule" fromto="0 0 0 .3 0 0" size=".03" rgba=".2 .7 .4 1"/>
            <body name="l4" pos=".3 0 0">
              <joint name="j4" type="hinge" axis="1 0 0"/>
              <geom type="box" size=".03 .05 .02" rgba=".7 .7 .7 1"/>
              <site name="ee" pos=".04 0 0" size=".01"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="target" mocap="true" pos=".5 .2 .5">
      <geom type="sphere" size=".025" rgba="1 0 0 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
)";

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Moves the arm along a smooth path; frame k of n.
void pose(const mjModel* m, mjData* d, int k) {
  const double s = 0.05 * k;
  for (int j = 0; j < m->nq; ++j) d->qpos[j] = 0.6 * std::sin(s + j);
  mj_forward(m, d);
}

struct Quality {
  const char* name;
  int samples;
  bool shadows;
};

struct BenchArgs {
  int frames = 120;
  int reps = 3;            // each figure is the best of `reps` interleaved repetitions
  std::string model_path;  // "": the inline model
  std::string out_dir = "/tmp";
};

// The command line into *a; false (after the usage on stderr) when it is not understood.
bool parseArgs(int argc, char** argv, BenchArgs* a) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      a->frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      a->reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--model") && i + 1 < argc)
      a->model_path = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      a->out_dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--frames N] [--reps R] [--model file.xml] [--out dir]\n", argv[0]);
      return false;
    }
  }
  return true;
}

// The model file, or the inline model when `path` is empty (through a virtual file system);
// nullptr with MuJoCo's message in `error` when it does not load.
mjModel* loadModel(const std::string& path, char* error, int error_size) {
  if (!path.empty()) return mj_loadXML(path.c_str(), nullptr, error, error_size);
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "bench.xml", static_cast<int>(std::strlen(kInlineModel)));
  std::memcpy(vfs.filedata[vfs.nfile - 1], kInlineModel, std::strlen(kInlineModel));
  mjModel* m = mj_loadXML("bench.xml", &vfs, error, error_size);
  mj_deleteVFS(&vfs);
  return m;
}

// 1) bare mjv_updateScene + mjr_render + mjr_readPixels, w x h [px]: frames per second.
double bareFps(const mjModel* m, mjData* d, int w, int h, const Quality& q, int frames) {
  OsmesaContext ctx(m, w, h, q.samples);
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjv_defaultScene(&scn);
  mjv_makeScene(m, &scn, 2000);
  mjv_defaultFreeCamera(m, &cam);
  mjv_defaultOption(&opt);
  scn.flags[mjRND_SHADOW] = q.shadows;
  scn.flags[mjRND_REFLECTION] = q.shadows;
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w * h * 3));
  ctx.makeCurrent();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    pose(m, d, k);
    mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(ctx.viewport(), &scn, ctx.mjr());
    mjr_readPixels(rgb.data(), nullptr, ctx.viewport(), ctx.mjr());
  }
  const double fps = frames / secondsSince(start);
  mjv_freeScene(&scn);
  return fps;
}

// Frame k's state and decorations: the pose, the trail point of site "ee" (when the model
// has one), the target, the overlay.
void decorate(const mjModel* m, mjData* d, int ee, SceneRenderer& r, int k) {
  pose(m, d, k);
  if (ee >= 0) {
    r.pushTrailPoint(Eigen::Vector3d(d->site_xpos[3 * ee], d->site_xpos[3 * ee + 1], d->site_xpos[3 * ee + 2]));
  }
  r.setTarget(Eigen::Vector3d(0.5, 0.2, 0.5));
  r.setOverlay(vmsim::render::runOverlay(k / 30.0, 0.01, "K=2", "dls"));
}

// 2) SceneRenderer alone (decorations + overlay + flip): frames per second.
double rendererFps(const mjModel* m, mjData* d, const SceneOptions& options, int frames) {
  const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
  SceneRenderer r(m, options);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    decorate(m, d, ee, r, k);
    r.render(d);
  }
  return frames / secondsSince(start);
}

// 3) SceneRenderer + VideoSink into out_dir (includes waiting for ffmpeg to finish): frames
// per second.
double videoFps(const mjModel* m, mjData* d, const SceneOptions& options, int frames, const std::string& out_dir) {
  const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
  SceneRenderer r(m, options);
  const std::string path =
      out_dir + "/vmsim_render_bench_" + std::to_string(options.width) + "x" + std::to_string(options.height) + ".mp4";
  const auto start = std::chrono::steady_clock::now();
  VideoSink sink(path, options.width, options.height);
  for (int k = 0; k < frames; ++k) {
    decorate(m, d, ee, r, k);
    sink.write(r.render(d));
  }
  sink.close();
  return frames / secondsSince(start);
}

// One line of the table: the best of a.reps interleaved repetitions of the three figures
// at w x h [px] and quality q.
void benchCase(const mjModel* m, mjData* d, int w, int h, const Quality& q, const BenchArgs& a) {
  SceneOptions options;
  options.width = w;
  options.height = h;
  options.msaa_samples = q.samples;
  options.shadows = q.shadows;
  options.reflections = q.shadows;
  double bare_best = 0, renderer_best = 0, video_best = 0;
  for (int rep = 0; rep < a.reps; ++rep) {
    bare_best = std::max(bare_best, bareFps(m, d, w, h, q, a.frames));
    renderer_best = std::max(renderer_best, rendererFps(m, d, options, a.frames));
    video_best = std::max(video_best, videoFps(m, d, options, a.frames, a.out_dir));
  }
  char size_text[32];
  std::snprintf(size_text, sizeof(size_text), "%dx%d", w, h);
  std::printf("%-10s %-22s %12.1f %14.1f %18.1f\n", size_text, q.name, bare_best, renderer_best, video_best);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  BenchArgs a;
  if (!parseArgs(argc, argv, &a)) return 2;
  char error[1000] = "";
  mjModel* m = loadModel(a.model_path, error, sizeof(error));
  if (m == nullptr) {
    std::fprintf(stderr, "cannot load model: %s\n", error);
    return 1;
  }
  mjData* d = mj_makeData(m);
  const int sizes[2][2] = {{640, 480}, {1280, 720}};
  const Quality qualities[2] = {{"shadows+4xMSAA", 4, true}, {"no shadows, no MSAA", 0, false}};
  std::printf("frames per case: %d, best of %d, model: %s\n", a.frames, a.reps,
              a.model_path.empty() ? "inline 4-joint arm" : a.model_path.c_str());
  std::printf("%-10s %-22s %12s %14s %18s\n", "size", "quality", "bare fps", "renderer fps", "render+mp4 fps");
  int code = 0;
  try {
    for (const auto& size : sizes) {
      for (const Quality& q : qualities) benchCase(m, d, size[0], size[1], q, a);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    code = 1;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return code;
}
