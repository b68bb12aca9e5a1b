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

}  // namespace

int main(int argc, char** argv) {
  int frames = 120;
  int reps = 3;  // each figure is the best of `reps` interleaved repetitions
  std::string model_path;
  std::string out_dir = "/tmp";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--model") && i + 1 < argc) model_path = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out_dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--frames N] [--reps R] [--model file.xml] [--out dir]\n",
                   argv[0]);
      return 2;
    }
  }
  char error[1000] = "";
  mjModel* m = nullptr;
  if (model_path.empty()) {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "bench.xml", static_cast<int>(std::strlen(kInlineModel)));
    std::memcpy(vfs.filedata[vfs.nfile - 1], kInlineModel, std::strlen(kInlineModel));
    m = mj_loadXML("bench.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
  } else {
    m = mj_loadXML(model_path.c_str(), nullptr, error, sizeof(error));
  }
  if (m == nullptr) {
    std::fprintf(stderr, "cannot load model: %s\n", error);
    return 1;
  }
  mjData* d = mj_makeData(m);
  const int sizes[2][2] = {{640, 480}, {1280, 720}};
  const Quality qualities[2] = {{"shadows+4xMSAA", 4, true}, {"no shadows, no MSAA", 0, false}};
  std::printf("frames per case: %d, best of %d, model: %s\n", frames, reps,
              model_path.empty() ? "inline 4-joint arm" : model_path.c_str());
  std::printf("%-10s %-22s %12s %14s %18s\n", "size", "quality", "bare fps", "renderer fps",
              "render+mp4 fps");
  try {
    for (const auto& size : sizes) {
      const int w = size[0];
      const int h = size[1];
      for (const Quality& q : qualities) {
        double bare_best = 0, renderer_best = 0, video_best = 0;
        for (int rep = 0; rep < reps; ++rep) {
          // 1) bare mjv_updateScene + mjr_render + mjr_readPixels
          double bare_fps = 0;
          {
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
            bare_fps = frames / secondsSince(start);
            mjv_freeScene(&scn);
          }
          SceneOptions options;
          options.width = w;
          options.height = h;
          options.msaa_samples = q.samples;
          options.shadows = q.shadows;
          options.reflections = q.shadows;
          const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
          auto decorate = [&](SceneRenderer& r, int k) {
            pose(m, d, k);
            if (ee >= 0) {
              r.pushTrailPoint(Eigen::Vector3d(d->site_xpos[3 * ee], d->site_xpos[3 * ee + 1],
                                               d->site_xpos[3 * ee + 2]));
            }
            r.setTarget(Eigen::Vector3d(0.5, 0.2, 0.5));
            r.setOverlay(vmsim::render::runOverlay(k / 30.0, 0.01, "K=2", "dls"));
          };
          // 2) SceneRenderer alone (decorations + overlay + flip)
          double renderer_fps = 0;
          {
            SceneRenderer r(m, options);
            const auto start = std::chrono::steady_clock::now();
            for (int k = 0; k < frames; ++k) {
              decorate(r, k);
              r.render(d);
            }
            renderer_fps = frames / secondsSince(start);
          }
          // 3) SceneRenderer + VideoSink (includes waiting for ffmpeg to finish)
          double video_fps = 0;
          {
            SceneRenderer r(m, options);
            const std::string path = out_dir + "/vmsim_render_bench_" + std::to_string(w) + "x" +
                                     std::to_string(h) + ".mp4";
            const auto start = std::chrono::steady_clock::now();
            VideoSink sink(path, w, h);
            for (int k = 0; k < frames; ++k) {
              decorate(r, k);
              sink.write(r.render(d));
            }
            sink.close();
            video_fps = frames / secondsSince(start);
          }
          bare_best = std::max(bare_best, bare_fps);
          renderer_best = std::max(renderer_best, renderer_fps);
          video_best = std::max(video_best, video_fps);
        }
        char size_text[32];
        std::snprintf(size_text, sizeof(size_text), "%dx%d", w, h);
        std::printf("%-10s %-22s %12.1f %14.1f %18.1f\n", size_text, q.name, bare_best,
                    renderer_best, video_best);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    mj_deleteData(d);
    mj_deleteModel(m);
    return 1;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
