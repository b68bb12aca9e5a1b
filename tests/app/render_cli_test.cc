// vmsim render / plot / run --plots as a user meets them: the MP4 is H.264 yuv420p of the
// requested size with ceil(duration * fps) frames that are not blank and change; the run's
// log is byte-identical to `vmsim run`; PNG frames; the target drawn at its projection; the
// plots decode; bad arguments exit 2; a missing ffmpeg is a clear error with no video.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/config/config.h"
#include "core/control/target.h"
#include "render/render_observer.h"
#include "sim/plant.h"
#include "tests/app/cli_test_support.h"
#include "tests/render/render_test_support.h"
#include "tests/required_tools.h"

namespace vmsim {
namespace {

using testing::repoPath;
using testing::runVmsim;
namespace fs = std::filesystem;
namespace rt = vmsim::render::testing;

std::string renderCliDir(const std::string& name) { return testing::freshTempDir("render_cli", name); }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command, returning stdout as bytes.
std::string capture(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

// key=value lines of ffprobe's default writer.
std::map<std::string, std::string> probe(const std::string& video) {
  const std::string text = capture(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
      video + "' 2>&1");
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

double stddev(const std::uint8_t* p, std::size_t n) {
  double s = 0, s2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    s += p[i];
    s2 += double(p[i]) * p[i];
  }
  const double mean = s / double(n);
  return std::sqrt(std::max(0.0, s2 / double(n) - mean * mean));
}

const char* kShort = "--set sim.duration=1 --fps 10 --size 160x120";

TEST(RenderCli, Mp4IsH264Yuv420pWithTheFrameCountAndTheRunLogOfVmsimRun) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  VMSIM_SKIP_WITHOUT("ffprobe", "ffmpeg");
  const std::string d = renderCliDir("mp4");
  const std::string cfg = repoPath("configs/default.yaml");
  const auto r = runVmsim("render " + cfg + " " + kShort + " --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames        10 at 10 fps, 160x120"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(d + "/video.mp4")) << r.output;
  EXPECT_TRUE(fs::exists(d + "/summary.json"));
  for (const auto& e : fs::directory_iterator(d)) {  // no temporaries left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }

  auto kv = probe(d + "/video.mp4");
  EXPECT_EQ(kv["codec_name"], "h264");
  EXPECT_EQ(kv["pix_fmt"], "yuv420p");
  EXPECT_EQ(kv["width"], "160");
  EXPECT_EQ(kv["height"], "120");
  // Frame rule: ceil(duration * fps) = ceil(1 s * 10 fps) = 10.
  EXPECT_EQ(kv["nb_read_frames"], "10");

  // Same run, same log: `vmsim run` with the same config and overrides.
  const std::string d2 = renderCliDir("mp4_run");
  const auto r2 = runVmsim("run " + cfg + " --set sim.duration=1 --out " + d2 + " -q");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  const std::string log_render = readFile(d + "/log.csv");
  ASSERT_FALSE(log_render.empty());
  EXPECT_TRUE(log_render == readFile(d2 + "/log.csv")) << "log.csv differs between render and run";

  // Decoded frames: not blank, and the picture changes over the second.
  const std::size_t frame_bytes = 160 * 120 * 3;
  const std::string raw = capture("ffmpeg -v error -i '" + d + "/video.mp4' -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  ASSERT_EQ(raw.size(), 10 * frame_bytes);
  const auto* px = reinterpret_cast<const std::uint8_t*>(raw.data());
  for (int i = 0; i < 10; ++i) {
    EXPECT_GT(stddev(px + i * frame_bytes, frame_bytes), 10.0) << "frame " << i << " looks blank";
  }
  double diff = 0;
  for (std::size_t i = 0; i < frame_bytes; ++i) diff += std::abs(int(px[i]) - int(px[9 * frame_bytes + i]));
  EXPECT_GT(diff / double(frame_bytes), 0.5) << "frame 9 equals frame 0";
}

// Ctrl-C during a render: exit 130 and a playable video.mp4 of the frames so far (the run's
// last tick is at sim_time_s, so frames t_i = i / 30 <= sim_time_s), no temporary files.
TEST(RenderCli, CtrlCFinishesAPlayableVideoOfTheFramesSoFar) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  VMSIM_SKIP_WITHOUT("ffprobe", "ffmpeg");
  const std::string d = renderCliDir("sigint");
  const int code =
      testing::interruptVmsim({"render", repoPath("configs/default.yaml"), "--set", "sim.duration=600", "--size",
                               "160x120", "--no-shadows", "--out", d},
                              d + ".stderr", [&] { return testing::hasFileStartingWith(d, "log.csv.tmp"); });
  EXPECT_EQ(code, 130);
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "video.mp4" || name == "log.csv" || name == "summary.json" || name == "config.effective.yaml" ||
                name == ".vmsim.lock")
        << name;
  }
  std::ifstream in(d + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(s.is_discarded());
  EXPECT_EQ(s["status"], "cancelled");
  const double t_end = s["sim_time_s"].get<double>();
  auto kv = probe(d + "/video.mp4");
  EXPECT_EQ(kv["codec_name"], "h264");
  EXPECT_EQ(std::stol(kv["nb_read_frames"]), static_cast<long>(std::floor(t_end * 30 + 1e-9)) + 1);
}

TEST(RenderCli, PngFramesHaveTheCountAndSizeAndTheTargetIsRedAtItsProjection) {
  const std::string d = renderCliDir("png");
  const std::string cfg = repoPath("configs/default.yaml");
  const auto r = runVmsim("render " + cfg + " --set sim.duration=0.5 --fps 10 --size 320x240 --png -q --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(d + "/video.mp4"));
  int count = 0;
  for (const auto& e : fs::directory_iterator(d + "/frames")) {
    (void)e;
    ++count;
  }
  EXPECT_EQ(count, 5);  // ceil(0.5 s * 10 fps)
  for (int i = 0; i < 5; ++i) {
    char name[64];
    std::snprintf(name, sizeof(name), "/frames/frame_%06d.png", i);
    const rt::RgbImage img = rt::readPngRgb(d + name);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
  }

  // Frame 0: the target at t = 0 projected with an independent pinhole model of the free
  // camera the render uses (runFreeCamera's spherical parameters).
  const Config config = loadConfigFile(cfg, {"sim.duration=0.5"});
  const Plant plant(config);
  const mjvCamera cam = render::runFreeCamera(plant, config, 320.0 / 240.0);
  const Eigen::Vector3d p = Target(config.target).at(0.0).p;
  const Eigen::Vector2d uv = rt::projectFreeCamera(p, cam, plant.model()->vis.global.fovy, 320, 240);
  const rt::RgbImage img = rt::readPngRgb(d + "/frames/frame_000000.png");
  const int x = static_cast<int>(std::lround(uv.x())), y = static_cast<int>(std::lround(uv.y()));
  ASSERT_TRUE(x >= 0 && x < 320 && y >= 0 && y < 240) << x << "," << y;
  EXPECT_TRUE(rt::redDominant(img.at(x, y))) << "(" << x << "," << y << ") = " << int(img.at(x, y)[0]) << " "
                                             << int(img.at(x, y)[1]) << " " << int(img.at(x, y)[2]);

  // A shorter render into the same directory leaves no stale frames.
  const auto r2 = runVmsim("render " + cfg + " --set sim.duration=0.2 --fps 10 --size 320x240 --png -q --out " + d);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  count = 0;
  for (const auto& e : fs::directory_iterator(d + "/frames")) {
    (void)e;
    ++count;
  }
  EXPECT_EQ(count, 2);
}

TEST(RenderCli, PlotAndRunPlotsWriteEveryFigureAsPngAndPdf) {
  VMSIM_SKIP_WITHOUT("gnuplot", "gnuplot-nox");
  const std::string d = renderCliDir("plot");
  const auto r = runVmsim("run " + repoPath("configs/default.yaml") + " --set sim.duration=1 -q --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto p = runVmsim("plot " + d);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  for (const char* name : {"error_norm", "velocities", "manipulability", "path"}) {
    const rt::RgbImage img = rt::readPngRgb(d + "/" + name + ".png");
    EXPECT_EQ(img.width, 1000) << name;
    EXPECT_EQ(img.height, 600) << name;
    EXPECT_EQ(readFile(d + "/" + name + ".pdf").rfind("%PDF-", 0), 0u) << name;
  }
  const std::string d2 = renderCliDir("run_plots");
  const auto r2 =
      runVmsim("run " + repoPath("configs/planar_dls_inside.yaml") + " --set sim.duration=1 --plots --out " + d2);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  for (const char* name : {"error_norm.png", "velocities.png", "manipulability.png", "path.png"}) {
    EXPECT_EQ(rt::readPngRgb(d2 + "/" + name).width, 1000) << name;
  }
  EXPECT_NE(r2.output.find("path.png/.pdf"), std::string::npos) << r2.output;  // --plots lists what it wrote
  // --log-y everywhere (run --plots, plot; --log-scale is its old name on plot).
  for (const std::string& cmd :
       {"plot " + d2 + " --log-scale", "plot " + d2 + " --log-y",
        "run " + repoPath("configs/planar_dls_inside.yaml") + " --set sim.duration=1 --plots --log-y -q --out " + d2}) {
    const auto lg = runVmsim(cmd);
    EXPECT_EQ(lg.exit_code, 0) << cmd << "\n" << lg.output;
  }
}

TEST(RenderCli, PlotOfAMissingDirOrLogExitsTwo) {
  const auto r = runVmsim("plot /nonexistent/vmsim_dir");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  const std::string d = renderCliDir("plot_empty");
  const auto r2 = runVmsim("plot " + d);
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_NE(r2.output.find("log.csv"), std::string::npos) << r2.output;
}

TEST(RenderCli, BadSizeFpsOrCameraExitTwoWithTheMessage) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  const std::string d = renderCliDir("bad");
  const std::string cfg = repoPath("configs/default.yaml") + " --set sim.duration=0.2 --out " + d;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--size 161x120", "must be even"},
      {"--size 640", "expected WIDTHxHEIGHT"},
      {"--size 8x8", "width must be in 16..7680"},
      {"--size 100000x480", "expected WIDTHxHEIGHT"},
      {"--fps 0", "--fps 0: must be > 0"},
      {"--fps -5", "must be > 0"},
      {"--fps 1000", "<= 240"},
      {"--fps abc", "--fps"},
      {"--camera nosuch --size 64x48", "camera 'nosuch' not found"},
      {"--camera follow:nobody --size 64x48", "body 'nobody' not found"},
      {"--overlay small", "--overlay 'small': allowed: full, compact, none"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = runVmsim("render " + cfg + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(d + "/video.mp4")) << args;
    EXPECT_FALSE(fs::exists(d + "/log.csv")) << args;
  }
}

TEST(RenderCli, FollowAndModelCamerasRender) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  const std::string d = renderCliDir("follow");
  const auto r = runVmsim("render " + repoPath("configs/uvms_kinematic.yaml") +
                          " --set sim.duration=0.3 --fps 10 --size 64x48 --camera follow --no-shadows -q --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(probe(d + "/video.mp4")["nb_read_frames"], "3");
  const auto r2 = runVmsim("render " + repoPath("configs/default.yaml") +
                           " --set sim.duration=0.3 --fps 10 --size 64x48 --camera overview -q --out " + d);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
}

TEST(RenderCli, OverlayModesRenderAndReplayTakesTheSameFlag) {
  VMSIM_SKIP_WITHOUT("ffmpeg", "ffmpeg");
  for (const char* mode : {"full", "compact", "none"}) {
    const std::string d = renderCliDir(std::string("overlay_") + mode);
    const auto r =
        runVmsim("render " + repoPath("configs/urdf_arm.yaml") +
                 " --set sim.duration=0.3 --fps 10 --size 96x72 --no-shadows -q --overlay " + mode + " --out " + d);
    ASSERT_EQ(r.exit_code, 0) << mode << "\n" << r.output;
    EXPECT_EQ(probe(d + "/video.mp4")["nb_read_frames"], "3") << mode;
    const auto replay = runVmsim("replay " + d + " --out " + renderCliDir(std::string("overlay_replay_") + mode) +
                                 " --fps 10 --size 96x72 --no-shadows -q --overlay " + mode);
    ASSERT_EQ(replay.exit_code, 0) << mode << "\n" << replay.output;
  }
  const std::string d = renderCliDir("overlay_bad_replay");
  const auto bad = runVmsim("replay " + d + " --overlay tiny");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--overlay 'tiny': allowed: full, compact, none"), std::string::npos) << bad.output;
}

TEST(RenderCli, WithoutFfmpegOnPathItIsAClearErrorAndNoVideo) {
  const std::string d = renderCliDir("noffmpeg");
  const std::string empty_path = renderCliDir("empty_path");
  const std::string cmd = "env PATH=" + empty_path + " " + std::string(VMSIM_BINARY) + " render " +
                          repoPath("configs/default.yaml") + " " + kShort + " --out " + d + " 2>&1; echo \"rc=$?\"";
  const std::string out = capture(cmd);
  EXPECT_NE(out.find("rc=1"), std::string::npos) << out;
  EXPECT_NE(out.find("'ffmpeg' executable was not found on PATH"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d + "/video.mp4"));
  EXPECT_FALSE(fs::exists(d + "/log.csv"));
  for (const auto& e : fs::directory_iterator(d)) ADD_FAILURE() << "left behind: " << e.path();
}

// A full disk: on a 40 KB tmpfs the video does not fit, and ffmpeg can still exit 0, leaving
// an MP4 without its moov box (unplayable). The render fails (exit 1) naming the video, and no
// video.mp4 and no temporary file are left.
TEST(RenderCli, AVideoThatDoesNotFitTheDiskIsAFailureAndLeavesNoVideo) {
  // A run that died between mount and umount leaves the tmpfs mounted at this fixed path,
  // which freshTempDir could not remove: unmount a leftover first (a no-op when none).
  std::system(("umount '" + ::testing::TempDir() + "/vmsim_render_cli_tiny_tmpfs' 2>/dev/null").c_str());
  const std::string mnt = renderCliDir("tiny_tmpfs");
  if (std::system(("mount -t tmpfs -o size=40k tmpfs '" + mnt + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "cannot mount a 40 KB tmpfs here (needs root / CAP_SYS_ADMIN)";
  }
  const std::string d = mnt + "/r";
  const std::string out = capture(std::string(VMSIM_BINARY) + " render " + repoPath("configs/planar2_tracking.yaml") +
                                  " --set sim.duration=5 --set output.log_every=1000 --size 320x240 -q --out " + d +
                                  " 2>&1; echo \"rc=$?\"");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d)) left.push_back(e.path().filename().string());
  std::system(("umount '" + mnt + "'").c_str());
  EXPECT_NE(out.find("rc=1"), std::string::npos) << out;
  EXPECT_NE(out.find("video.mp4"), std::string::npos) << out;
  for (const std::string& f : left) {
    EXPECT_NE(f, "video.mp4") << out;
    EXPECT_EQ(f.find(".tmp."), std::string::npos) << "temporary file left: " << f;  // core/io/atomic_file.h temp names
  }
}

}  // namespace
}  // namespace vmsim
