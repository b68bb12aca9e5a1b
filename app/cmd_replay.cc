// vmsim replay: the video of a finished run from its log, without simulating again;
// vmsim export: the run's states as MJCF keyframes.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/render_args.h"
#include "core/io/atomic_file.h"
#include "core/io/number_format.h"
#include "render/log_replay.h"
#include "render/png_writer.h"
#include "render/progress_bar.h"
#include "render/render_observer.h"
#include "render/subprocess.h"
#include "render/video_sink.h"
#include "sim/model/mujoco_model.h"

namespace vmsim::app {

namespace fs = std::filesystem;

namespace {

struct ReplayArgs {
  std::string dir;
  std::string out;
  VideoArgs video;
  bool quiet = false;
};

// Where the frames go: OUT/frames/ with --png, else OUT/video.mp4 through ffmpeg (throws
// std::runtime_error when it is not on PATH); *written: the path that names them in messages.
std::unique_ptr<render::FrameSink> openReplaySink(const std::string& out, const VideoArgs& video, FrameSize size,
                                                  std::string* written) {
  *written = (fs::path(out) / "video.mp4").string();
  if (video.png) {
    *written = (fs::path(out) / "frames").string();
    ensureDirectory(*written);
    auto sink = std::make_unique<render::PngSequenceSink>(*written, size.width, size.height);
    *written += "/frame_NNNNNN.png";
    return sink;
  }
  if (render::findExecutable("ffmpeg").empty()) {
    throw std::runtime_error("cannot write " + *written +
                             ": the 'ffmpeg' executable was not found on PATH (or use --png)");
  }
  render::VideoOptions vo;
  vo.fps = video.fps;
  return std::make_unique<render::VideoSink>(*written, size.width, size.height, vo);
}

int runReplayCommand(const ReplayArgs& a) {
  const FrameSize size = parseFrameSize(a.video.size);
  checkFps(a.video.fps);
  if (!fs::is_directory(a.dir)) throw std::invalid_argument("run directory '" + a.dir + "' does not exist");
  installMujocoHooks();
  render::LoggedRun run(a.dir);
  const std::string out = a.out.empty() ? a.dir : a.out;
  ensureDirectory(out);
  std::string written;
  const std::unique_ptr<render::FrameSink> sink = openReplaySink(out, a.video, size, &written);
  const long frames = render::renderFrameCount(run.config().sim.duration, a.video.fps);
  render::ProgressBar bar(a.quiet ? 0 : frames, "replay", a.quiet ? -1 : 2);
  render::RenderObserver observer(sink.get(), renderSettings(a.video, size), &bar);
  // The same calls the run made: the initial pose, then every logged tick, then the end.
  run.plant().refreshKinematics();  // the initial pose, as the run had it at onStart
  observer.onStart(run.plant(), run.config());
  for (std::size_t r = 0; r < run.rows(); ++r) {
    run.applyRow(r);
    observer.onTick(run.plant(), run.tick(r));
  }
  observer.onFinish(run.plant(), run.result());
  sink->close();
  bar.finish();
  if (!a.quiet) {
    std::cout << "replay " << a.dir << ": " << run.rows() << " logged ticks -> " << observer.framesWritten()
              << " frames at " << formatNumber(a.video.fps) << " fps, " << size.width << "x" << size.height << " -> "
              << written << "\n";
  }
  return kExitOk;
}

}  // namespace

CommandRunner addReplayCommand(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Render the video of a finished run from DIR/log.csv and DIR/config.effective.yaml without simulating "
      "again: OUT/video.mp4, the frames `vmsim render` draws for the same config (same --fps, --size, --camera)");
  cmd->add_option("dir", a->dir, "Run directory (the --out of `vmsim run` or `vmsim render`)")->required();
  cmd->add_option("--out", a->out, "Output directory (default: DIR)");
  addVideoOptions(cmd, &a->video);
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return [a] { return guarded("replay", [a] { return runReplayCommand(*a); }); };
}

CommandRunner addExportCommand(CLI::App& app) {
  struct Args {
    std::string dir;
    std::string keyframes;
    double every = 0.1;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a finished run's states (DIR/log.csv, DIR/config.effective.yaml) as MJCF keyframes: FILE is a "
      "<mujoco><keyframe> file to <include> in the model, one <key> (time, qpos, mocap pose) per --every seconds, "
      "for MuJoCo's own viewer (its key slider)");
  cmd->add_option("dir", a->dir, "Run directory (the --out of `vmsim run` or `vmsim render`)")->required();
  cmd->add_option("--keyframes", a->keyframes, "Output MJCF file")->required();
  cmd->add_option("--every", a->every, "Seconds between keys (0: every logged tick)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  return [a] {
    return guarded("export", [a] {
      if (!fs::is_directory(a->dir)) throw std::invalid_argument("run directory '" + a->dir + "' does not exist");
      render::LoggedRun run(a->dir);
      const mjModel* m = run.plant().model();
      const mjData* d = run.plant().data();
      std::ostringstream xml;
      xml.precision(17);
      xml << "<!-- vmsim export of " << a->dir << ": the run's states as keyframes; add <include file=\""
          << fs::path(a->keyframes).filename().string() << "\"/> to the model's <mujoco> -->\n<mujoco>\n  <keyframe>\n";
      double next = -1e300;
      long keys = 0;
      for (std::size_t r = 0; r < run.rows(); ++r) {
        const double t = run.log().column("t")[r];
        if (t + 1e-9 < next && r + 1 != run.rows()) continue;
        next = t + a->every;
        run.applyRow(r);
        char name[48];
        std::snprintf(name, sizeof(name), "t=%.3f", t);
        xml << "    <key name=\"" << name << "\" time=\"" << t << "\" qpos=\"";
        for (int i = 0; i < m->nq; ++i) xml << (i ? " " : "") << d->qpos[i];
        xml << "\"";
        if (m->nmocap > 0) {
          xml << " mpos=\"";
          for (int i = 0; i < 3 * m->nmocap; ++i) xml << (i ? " " : "") << d->mocap_pos[i];
          xml << "\" mquat=\"";
          for (int i = 0; i < 4 * m->nmocap; ++i) xml << (i ? " " : "") << d->mocap_quat[i];
          xml << "\"";
        }
        xml << "/>\n";
        ++keys;
      }
      xml << "  </keyframe>\n</mujoco>\n";
      writeFileAtomically(a->keyframes, xml.str());
      std::cout << "export " << a->dir << ": " << keys << " keyframes (nq = " << m->nq << ") -> " << a->keyframes
                << "\n";
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
